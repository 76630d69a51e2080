// The enum <-> text convention (enum_text.hpp): names from one table, the
// inverse of toString, and the error that lists the valid names.
#include "catchopt/core/enum_text.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace catchopt::enum_text_test {

enum class Colour { kRed, kGreen, kDeepBlue };
constexpr std::array<EnumName<Colour>, 3> enumNames(Colour) {
  return {{{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kDeepBlue, "deep_blue"}}};
}

enum class Single { kOnly };
constexpr std::array<EnumName<Single>, 1> enumNames(Single) { return {{{Single::kOnly, "only"}}}; }

enum class Unnamed { kA };

static_assert(NamedEnum<Colour>);
static_assert(!NamedEnum<Unnamed>, "an enum without a table has no text form");
static_assert(toString(Colour::kDeepBlue) == "deep_blue", "usable in constant expressions");
static_assert(parseEnum<Colour>("green") == Colour::kGreen);

TEST(EnumText, ParseIsTheInverseOfToString) {
  for (const auto& entry : enumNames(Colour{})) {
    EXPECT_EQ(parseEnum<Colour>(toString(entry.value)), entry.value) << entry.name;
    EXPECT_EQ(parseEnumOrThrow<Colour>(entry.name, "colour"), entry.value);
  }
}

TEST(EnumText, UnknownNamesAreRefused) {
  EXPECT_FALSE(parseEnum<Colour>("Red"));  // names are exact, case included
  EXPECT_FALSE(parseEnum<Colour>(""));
  EXPECT_FALSE(parseEnum<Colour>("deep blue"));
  EXPECT_EQ(toString(static_cast<Colour>(7)), "unknown");
}

TEST(EnumText, TheErrorListsEveryValidName) {
  EXPECT_EQ(enumNameList<Colour>(), "red, green or deep_blue");
  EXPECT_EQ(enumNameList<Single>(), "only");
  try {
    parseEnumOrThrow<Colour>("purple", "--colour");
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "--colour: expected red, green or deep_blue, got 'purple'");
  }
}

}  // namespace catchopt::enum_text_test
