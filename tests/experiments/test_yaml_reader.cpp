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

}  // namespace
}  // namespace catchopt::experiments
