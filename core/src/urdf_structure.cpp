#include "urdf_structure.hpp"

#include <map>
#include <set>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt::detail {

namespace {

// Index just past the end of the markup starting at text[i] ('<'), which is
// not an ordinary tag: a comment, CDATA, a declaration or a processing
// instruction. npos when unterminated (the XML parser then reports it).
std::size_t skipSpecial(const std::string& xml, std::size_t i) {
  auto past = [&](const char* terminator, std::size_t length) {
    const std::size_t end = xml.find(terminator, i);
    return end == std::string::npos ? end : end + length;
  };
  if (xml.compare(i, 4, "<!--") == 0) return past("-->", 3);
  if (xml.compare(i, 9, "<![CDATA[") == 0) return past("]]>", 3);
  if (xml.compare(i, 2, "<?") == 0) return past("?>", 2);
  // <!DOCTYPE ...> may hold an internal subset in [...].
  int brackets = 0;
  for (std::size_t k = i; k < xml.size(); ++k) {
    if (xml[k] == '[') ++brackets;
    if (xml[k] == ']') --brackets;
    if (xml[k] == '>' && brackets <= 0) return k + 1;
  }
  return std::string::npos;
}

// Index of the '>' closing the tag at text[i], skipping quoted attribute values.
std::size_t tagEnd(const std::string& xml, std::size_t i) {
  char quote = 0;
  for (std::size_t k = i + 1; k < xml.size(); ++k) {
    const char c = xml[k];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return k;
    }
  }
  return std::string::npos;
}

}  // namespace

void checkXmlDepth(const std::string& xml, const std::string& source_name) {
  int depth = 0;
  for (std::size_t i = xml.find('<'); i != std::string::npos && i < xml.size(); i = xml.find('<', i)) {
    if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "<?") == 0) {
      i = skipSpecial(xml, i);
      continue;
    }
    const std::size_t end = tagEnd(xml, i);
    if (end == std::string::npos) return;  // unterminated: the parser's error
    if (xml[i + 1] == '/') {
      --depth;
    } else if (xml[end - 1] != '/') {
      if (++depth > kMaxUrdfXmlDepth) {
        throw ModelError(source_name + ": XML elements nested deeper than " + std::to_string(kMaxUrdfXmlDepth) +
                         " levels (the limit for a URDF)");
      }
    }
    i = end + 1;
  }
}

void checkKinematicTree(const std::vector<JointLinks>& joints, const std::string& source_name) {
  if (joints.size() > static_cast<std::size_t>(kMaxUrdfJoints)) {
    throw ModelError(source_name + ": " + std::to_string(joints.size()) + " joints, more than the limit of " +
                     std::to_string(kMaxUrdfJoints));
  }
  std::map<std::string, const JointLinks*> parent_joint;  // child link -> the joint that moves it
  for (const JointLinks& joint : joints) {
    const std::string element = "joint " + quotedText(joint.joint);
    if (joint.parent == joint.child) {
      throw ModelError(source_name + ": " + element + ": link " + quotedText(joint.child) + " is its own parent");
    }
    const auto [found, inserted] = parent_joint.emplace(joint.child, &joint);
    if (!inserted) {
      throw ModelError(source_name + ": " + element + ": link " + quotedText(joint.child) +
                       " already has a parent (joint " + quotedText(found->second->joint) +
                       "); a URDF is a tree, one parent per link");
    }
  }
  // With one parent per link, following parents from any link either ends at
  // a root or comes back: a cycle. Each walk is at most joints.size() steps.
  for (const JointLinks& joint : joints) {
    std::string link = joint.parent;
    for (std::size_t steps = 0;; ++steps) {
      const auto up = parent_joint.find(link);
      if (up == parent_joint.end()) break;
      if (up->second == &joint || steps > joints.size()) {
        throw ModelError(source_name + ": joint " + quotedText(joint.joint) +
                         ": the joints form a cycle (link " + quotedText(joint.child) +
                         " is its own ancestor); a URDF is a tree");
      }
      link = up->second->parent;
    }
  }
}

}  // namespace catchopt::detail
