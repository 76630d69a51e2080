#include "urdf_structure.hpp"

#include <algorithm>
#include <cstdio>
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

// Length of the well-formed UTF-8 sequence at text[i], 0 when there is none
// (RFC 3629, section 4: the second byte's range depends on the lead byte so
// that overlong forms, surrogates and code points above U+10FFFF are out).
// Written here rather than taken from a library: no dependency of the
// project offers a UTF-8 check that names the offending byte (nlohmann-json
// only throws while serializing), and the table is the standard's.
std::size_t utf8SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char second_low = 0x80, second_high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) second_low = 0xA0;   // overlong below U+0800
    if (lead == 0xED) second_high = 0x9F;  // surrogates U+D800..U+DFFF
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) second_low = 0x90;   // overlong below U+10000
    if (lead == 0xF4) second_high = 0x8F;  // above U+10FFFF
  } else {
    return 0;  // a continuation byte, C0/C1 (overlong ASCII) or F5..FF
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < second_low || byte(i + 1) > second_high) return 0;
  for (std::size_t k = i + 2; k < i + length; ++k) {
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  }
  return length;
}

std::string lineAndColumn(const std::string& text, std::size_t i) {
  const auto before = text.begin() + static_cast<std::ptrdiff_t>(i);
  const auto line = 1 + std::count(text.begin(), before, '\n');
  const std::size_t line_start = i == 0 ? std::string::npos : text.rfind('\n', i - 1);
  const std::size_t column = line_start == std::string::npos ? i + 1 : i - line_start;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

void checkUrdfText(const std::string& xml, const std::string& source_name) {
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '\0') {
      throw ModelError(source_name + ": not a text file: a NUL byte at " + lineAndColumn(xml, i));
    }
    const std::size_t length = utf8SequenceLength(xml, i);
    if (length == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(xml[i])));
      throw ModelError(source_name + ": not UTF-8 text: byte " + hex + " at " + lineAndColumn(xml, i) +
                       " does not begin a well-formed UTF-8 character (a URDF is read as UTF-8)");
    }
    i += length;
  }
}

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
