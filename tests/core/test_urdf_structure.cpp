// URDF structure checked before any walk: the text's encoding, cycles, a
// second parent, a link its own parent, nesting depth, joint count
// (core/src/urdf_structure.hpp).
#include <gtest/gtest.h>

#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/urdf.hpp"

namespace catchopt {
namespace {

std::string link(const std::string& name) {
  return "<link name=\"" + name +
         "\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>";
}
std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
}
std::string robot(const std::string& body) { return "<robot name=\"r\"><link name=\"base\"/>" + body + "</robot>"; }

std::string errorOf(const std::string& xml) {
  try {
    (void)parseUrdf(xml, "r.urdf");
  } catch (const ModelError& error) {
    return error.what();
  }
  return "";
}

TEST(UrdfStructure, AValidChainLoads) {
  const Model model = parseUrdf(robot(link("a") + link("b") + joint("j1", "base", "a") + joint("j2", "a", "b")), "r");
  EXPECT_EQ(model.nq, 2);
}

TEST(UrdfStructure, ACycleIsRefusedBeforeAnyWalk) {
  // a -> b -> c -> a with no way in from base: every link of the loop has one parent.
  const std::string cycle =
      robot(link("a") + link("b") + link("c") + joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a"));
  EXPECT_NE(errorOf(cycle).find("form a cycle"), std::string::npos) << errorOf(cycle);
}

TEST(UrdfStructure, ASecondParentIsRefusedNamingBothJoints) {
  const std::string xml = robot(link("a") + link("b") + joint("j1", "base", "a") + joint("j2", "a", "b") +
                                joint("j3", "b", "a"));
  const std::string error = errorOf(xml);
  EXPECT_NE(error.find("joint 'j3': link 'a' already has a parent (joint 'j1')"), std::string::npos) << error;
}

TEST(UrdfStructure, ALinkItsOwnParentIsRefused) {
  EXPECT_NE(errorOf(robot(link("a") + joint("j1", "base", "a") + joint("j2", "a", "a"))).find("its own parent"),
            std::string::npos);
}

TEST(UrdfStructure, DeepNestingIsRefusedWithoutRecursion) {
  std::string xml = "<robot name=\"deep\">";
  for (int i = 0; i < 20000; ++i) xml += "<a>";
  for (int i = 0; i < 20000; ++i) xml += "</a>";
  xml += "</robot>";
  EXPECT_NE(errorOf(xml).find("nested deeper than 64"), std::string::npos) << errorOf(xml);
  // Comments, CDATA and self-closing tags do not count as levels.
  std::string flat = "<!-- <a><a><a> --><robot name=\"r\"><![CDATA[<<<<]]>";
  for (int i = 0; i < 200; ++i) flat += "<x/>";
  flat += link("base") + "</robot>";
  EXPECT_EQ(errorOf(flat).find("nested"), std::string::npos) << errorOf(flat);
}

TEST(UrdfStructure, WellFormedUtf8NamesOfEveryLengthLoad) {
  // Two-, three- and four-byte characters, the last one U+10FFFF and the
  // edges of the ranges RFC 3629 excludes (U+0800 after E0, U+D7FF before
  // the surrogates, U+10000 after F0).
  const std::string names[] = {"gelenk_\xC3\xBC", "\xE0\xA0\x80_\xED\x9F\xBF", "\xF0\x90\x80\x80_\xF4\x8F\xBF\xBF"};
  for (const std::string& name : names) {
    const Model model = parseUrdf(robot(link(name) + joint("j1", "base", name)), "r");
    EXPECT_EQ(model.nq, 1) << escapedText(name);
  }
}

TEST(UrdfStructure, TextThatIsNotUtf8IsRefusedAtItsByte) {
  // The first is what a fuzzer found: a two-byte lead (D7) as the last byte
  // of an unterminated attribute, over which TinyXML stepped past the end.
  const std::string fuzz_finding = "<?xml version=\"1.0\"be\"></lin\xFF?k><Link name=\"1a1#&;rial$<masst>\n\xD7";
  EXPECT_NE(errorOf(fuzz_finding).find("not UTF-8 text: byte 0xFF at line 1, column 29"), std::string::npos)
      << errorOf(fuzz_finding);
  const std::string valid = robot(link("a") + joint("j1", "base", "a"));
  const std::string cut_sequences[] = {"\xD7", "\xE2\x82", "\xF0\x9F\x98"};
  for (const std::string& cut : cut_sequences) {
    EXPECT_NE(errorOf(valid + "\n" + cut).find("at line 2, column 1"), std::string::npos) << errorOf(valid + "\n" + cut);
  }
  const std::string malformed[] = {
      "\x80",              // a continuation byte with no lead
      "\xC0\xAF",          // overlong '/'
      "\xE0\x9F\xBF",      // overlong below U+0800
      "\xED\xA0\x80",      // a surrogate, U+D800
      "\xF4\x90\x80\x80",  // above U+10FFFF
      "\xF5\x80\x80\x80",  // a lead byte RFC 3629 does not allow
      "\xC3\x28",          // a lead followed by ASCII
  };
  for (const std::string& bytes : malformed) {
    const std::string xml = robot("<link name=\"x" + bytes + "\"/>");
    const std::string error = errorOf(xml);
    EXPECT_NE(error.find("not UTF-8 text"), std::string::npos) << escapedText(bytes) << ": " << error;
    EXPECT_NE(error.find("column 49"), std::string::npos) << escapedText(bytes) << ": " << error;
  }
  std::string with_nul = valid;
  with_nul.insert(10, 1, '\0');
  EXPECT_NE(errorOf(with_nul).find("a NUL byte at line 1, column 11"), std::string::npos) << errorOf(with_nul);
}

TEST(UrdfStructure, TooManyJointsAreRefused) {
  std::string body = link("l0");
  for (int i = 0; i < 300; ++i) {
    // std::string("l") +, not "l" +: GCC 12 warns falsely (-Wrestrict) on the latter.
    const std::string parent = std::string("l").append(std::to_string(i));
    const std::string child = std::string("l").append(std::to_string(i + 1));
    body += link(child);
    body += joint(std::string("j").append(std::to_string(i)), parent, child);
  }
  EXPECT_NE(errorOf("<robot name=\"r\">" + body + "</robot>").find("300 joints, more than the limit of 256"),
            std::string::npos);
}

TEST(UrdfStructure, NamesInMessagesAreEscapedOnOneLine) {
  const std::string name = "a\nb" + std::string(500, 'x');
  const std::string error = errorOf(robot(
      "<link name=\"" + name + "\"><inertial><mass value=\"-1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>" + joint("j1", "base", name)));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_LT(error.size(), 300u) << error;
}

}  // namespace
}  // namespace catchopt
