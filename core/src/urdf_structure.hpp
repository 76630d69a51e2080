#pragma once
// Bounds on a URDF checked before any parser or walk recurses or loops:
// on the raw text, its encoding (TinyXML steps over a UTF-8 sequence by its
// lead byte's length, so a sequence cut short by the end of the text makes
// it read past the terminator) and the XML nesting depth (TinyXML recurses
// once per level, so a document nested 20,000 deep would overflow the
// stack); and the kinematic tree (one parent per link, no cycle, a bounded
// chain) on the joints' parent/child names, before urdfdom's tree is walked.

#include <string>
#include <utility>
#include <vector>

namespace catchopt::detail {

/// Deepest XML element nesting accepted in a URDF (a real one is 3-4 deep).
inline constexpr int kMaxUrdfXmlDepth = 64;
/// Most joints in a URDF (and so the longest chain); the IRB 120 has 7.
inline constexpr int kMaxUrdfJoints = 256;
/// Largest URDF file accepted, in bytes.
inline constexpr std::size_t kMaxUrdfBytes = 16u << 20;

/// Throws ModelError when xml holds a NUL byte (the parsers would stop
/// there and read a shortened file) or is not well-formed UTF-8 (RFC 3629:
/// no truncated, overlong or surrogate sequence, nothing above U+10FFFF),
/// naming the first offending byte's line and column.
void checkUrdfText(const std::string& xml, const std::string& source_name);

/// Throws ModelError when the elements of xml nest deeper than kMaxUrdfXmlDepth.
void checkXmlDepth(const std::string& xml, const std::string& source_name);

/// One joint's name and its parent and child link names.
struct JointLinks {
  std::string joint, parent, child;
};

/// Throws ModelError for more than kMaxUrdfJoints joints, a link that is
/// the child of two joints, a joint whose child is its own ancestor (a
/// cycle) or a joint naming itself parent and child.
void checkKinematicTree(const std::vector<JointLinks>& joints, const std::string& source_name);

}  // namespace catchopt::detail
