#include <gtest/gtest.h>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(YamlReader, ReadsTypedValuesWithPaths) {
  const auto root = YamlReader::fromString("solve:\n  N: 50\n  b_init: 2.5\n  name: x\n  on: true\n  q: [1, 2.5]\n",
                                           "cfg.yaml");
  const auto solve = root.child("solve");
  EXPECT_EQ(solve.path(), "solve");
  EXPECT_EQ(solve.getInt("N"), 50);
  EXPECT_DOUBLE_EQ(solve.getDouble("b_init"), 2.5);
  EXPECT_EQ(solve.getString("name"), "x");
  EXPECT_TRUE(solve.getBool("on"));
  EXPECT_EQ(solve.getDoubles("q"), (std::vector<double>{1.0, 2.5}));
  EXPECT_FALSE(solve.optionalDouble("missing").has_value());
}

TEST(YamlReader, RefusesWrongTypesAndUnknownKeysByPath) {
  const auto root = YamlReader::fromString("solve:\n  N: abc\n  b: .inf\n  q: [1, x]\n  extra: 1\n", "cfg.yaml");
  const auto solve = root.child("solve");
  EXPECT_EQ(errorOf([&] { solve.getInt("N"); }), "cfg.yaml: solve.N: expected an integer, got 'abc'");
  EXPECT_NE(errorOf([&] { solve.getDouble("b"); }).find("solve.b: expected a finite number"), std::string::npos);
  EXPECT_NE(errorOf([&] { solve.getDoubles("q"); }).find("solve.q: element 1"), std::string::npos);
  EXPECT_NE(errorOf([&] { solve.rejectUnknownKeys({"N", "b", "q"}); }).find("solve.extra: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { root.child("nothing"); }).find("nothing: missing"), std::string::npos);
  EXPECT_NE(errorOf([] { YamlReader::fromFile("/nonexistent/x.yaml"); }).find("cannot read"), std::string::npos);
  EXPECT_NE(errorOf([] { YamlReader::fromString("[1, 2]", "l.yaml"); }).find("expected a map"), std::string::npos);
}

TEST(YamlReader, DuplicateKeysAreRefusedWithTheirPath) {
  const std::string error = errorOf([] { YamlReader::fromString("a: 1\nsolve:\n  N: 5\n  N: 6\n", "cfg.yaml"); });
  EXPECT_EQ(error, "cfg.yaml:4: solve.N: duplicate key (each key may appear once in a map)");
  EXPECT_NE(errorOf([] { YamlReader::fromString("a: 1\na: 2\n", "cfg.yaml"); }).find("a: duplicate key"),
            std::string::npos);
  // The same key in two maps is fine.
  EXPECT_NO_THROW(YamlReader::fromString("x: {N: 1}\ny: {N: 2}\nl: [{N: 1}, {N: 2}]\n"));
}

TEST(YamlReader, KeysThatAreNotPlainTextAreRefused) {
  for (const char* text : {"[a, b]: 1\n", "{a: 1}: 2\n", "? - a\n: 1\n", "x: &k name\n*k : 1\n", "~: 1\n"}) {
    EXPECT_NE(errorOf([text] { YamlReader::fromString(text, "cfg.yaml"); }).find("a key must be plain text"),
              std::string::npos)
        << text;
  }
}

TEST(YamlReader, NestingIsBoundedBeforeTheTreeIsBuilt) {
  const std::string deep = "a: " + std::string(20000, '[') + std::string(20000, ']') + "\n";
  EXPECT_NE(errorOf([&] { YamlReader::fromString(deep, "cfg.yaml"); }).find("nested deeper than 32 levels"),
            std::string::npos);
  std::string ok = "a: " + std::string(30, '[') + std::string(30, ']') + "\n";
  EXPECT_NO_THROW(YamlReader::fromString(ok));
}

TEST(YamlReader, EchoedTextIsEscapedAndCut) {
  const auto root = YamlReader::fromString("\"bad\\nkey\": 1\nN: " + std::string(1 << 20, '9') + "x\n", "cfg.yaml");
  const std::string unknown = errorOf([&] { root.rejectUnknownKeys({"N"}); });
  EXPECT_NE(unknown.find("bad\\nkey: unknown key"), std::string::npos) << unknown;
  const std::string long_value = errorOf([&] { (void)root.getDouble("N"); });
  EXPECT_NE(long_value.find("bytes)"), std::string::npos);
  EXPECT_LT(long_value.size(), 200u);
}

TEST(YamlReader, SubnormalNumbersAreFinite) {
  const auto root = YamlReader::fromString("tiny: 1e-320\nhuge: 1e999\nhex: 0x10\n");
  EXPECT_GT(root.getDouble("tiny"), 0.0);
  EXPECT_LT(root.getDouble("tiny"), 1e-300);
  EXPECT_NE(errorOf([&] { (void)root.getDouble("huge"); }).find("expected a finite number"), std::string::npos);
}

}  // namespace
}  // namespace catchopt::experiments
