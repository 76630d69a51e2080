#include "urdf_numbers.hpp"

#include <tinyxml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "urdf_structure.hpp"

namespace catchopt::detail {

namespace {

struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;  ///< numbers expected in the value
};

// The attributes urdf.cpp turns into model figures.
constexpr NumericAttribute kNumericAttributes[] = {
    {"origin", "xyz", 3},   {"origin", "rpy", 3},  {"axis", "xyz", 3},      {"mass", "value", 1},
    {"inertia", "ixx", 1},  {"inertia", "ixy", 1}, {"inertia", "ixz", 1},   {"inertia", "iyy", 1},
    {"inertia", "iyz", 1},  {"inertia", "izz", 1}, {"limit", "lower", 1},   {"limit", "upper", 1},
    {"limit", "effort", 1}, {"limit", "velocity", 1}, {"dynamics", "friction", 1}, {"dynamics", "damping", 1},
};

bool finiteNumbers(const char* text, int expected) {
  std::istringstream tokens(text);
  std::string token;
  int count = 0;
  while (tokens >> token) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) return false;
    ++count;
  }
  return count == expected;
}

std::string owner(const TiXmlElement* element) {
  for (const TiXmlNode* node = element; node != nullptr; node = node->Parent()) {
    const TiXmlElement* e = node->ToElement();
    if (e == nullptr) continue;
    const std::string tag = e->ValueStr();
    if (tag == "link" || tag == "joint") {
      const char* name = e->Attribute("name");
      return tag + " " + quotedText(name != nullptr ? name : "?") + " ";
    }
  }
  return "";
}

void checkElement(const TiXmlElement* element, const std::string& source_name) {
  for (const NumericAttribute& numeric : kNumericAttributes) {
    if (element->ValueStr() != numeric.element) continue;
    const char* value = element->Attribute(numeric.attribute);
    if (value == nullptr || finiteNumbers(value, numeric.count)) continue;
    throw ModelError(source_name + ": " + owner(element) + "<" + numeric.element + " " + numeric.attribute + "=" +
                     quotedText(value) + ">: expected " + (numeric.count == 1 ? "a finite number" : "3 finite numbers"));
  }
  for (const TiXmlElement* child = element->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    checkElement(child, source_name);
  }
}

// The parent and child link names of the robot's joints.
std::vector<JointLinks> jointLinks(const TiXmlElement& robot) {
  auto linkOf = [](const TiXmlElement& joint, const char* tag) {
    const TiXmlElement* element = joint.FirstChildElement(tag);
    const char* link = element != nullptr ? element->Attribute("link") : nullptr;
    return std::string(link != nullptr ? link : "");
  };
  std::vector<JointLinks> joints;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    joints.push_back({name != nullptr ? name : "", linkOf(*joint, "parent"), linkOf(*joint, "child")});
  }
  return joints;
}

}  // namespace

void checkUrdfNumbers(const std::string& xml, const std::string& source_name) {
  checkUrdfText(xml, source_name);
  checkXmlDepth(xml, source_name);
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    throw ModelError(source_name + ": not XML: " + document.ErrorDesc() + " (line " +
                     std::to_string(document.ErrorRow()) + ")");
  }
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw ModelError(source_name + ": not a valid URDF: the root element must be <robot>");
  }
  checkElement(robot, source_name);
  checkKinematicTree(jointLinks(*robot), source_name);
}

}  // namespace catchopt::detail
