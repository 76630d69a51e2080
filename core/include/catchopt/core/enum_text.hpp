#pragma once
// One convention for enum <-> text across the tree.
//
// An enum that has a text form declares, beside itself and in its own
// namespace, one constexpr table of {value, name} pairs:
//
//   enum class Verdict { kAgree, kFailed };
//   constexpr std::array<EnumName<Verdict>, 2> enumNames(Verdict) {
//     return {{{Verdict::kAgree, "agree"}, {Verdict::kFailed, "failed"}}};
//   }
//
// The argument only selects the table (found by argument-dependent lookup);
// its value is ignored. The templates below then give every such enum the
// same three operations:
//
//   toString(value)                  the name ("unknown" for a value not in the table)
//   parseEnum<E>(text)               std::optional<E>, nullopt for an unknown name
//   parseEnumOrThrow<E>(text, what)  E, or InputError "<what>: expected a, b
//                                    or c, got '<text>'"
//
// and enumNameList<E>() ("a, b or c") for help and error text. Names are the
// text users type in files and flags: lower case, words joined by '_' or '-'.

#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "catchopt/core/error.hpp"

namespace catchopt {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

/// An enum with a table enumNames(E) in its namespace.
template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires(E value) {
  { enumNames(value).size() };
  { enumNames(value)[0].name } -> std::convertible_to<std::string_view>;
};

template <NamedEnum E>
constexpr std::string_view toString(E value) {
  for (const auto& entry : enumNames(E{})) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

template <NamedEnum E>
constexpr std::optional<E> parseEnum(std::string_view text) {
  for (const auto& entry : enumNames(E{})) {
    if (entry.name == text) return entry.value;
  }
  return std::nullopt;
}

/// Every name of E in table order, "a, b or c".
template <NamedEnum E>
std::string enumNameList() {
  const auto names = enumNames(E{});
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) list += k + 1 == names.size() ? " or " : ", ";
    list += names[k].name;
  }
  return list;
}

/// what: the option or key the text came from, for the message (e.g.
/// "--progress"); the message lists every valid name.
template <NamedEnum E>
E parseEnumOrThrow(std::string_view text, std::string_view what) {
  if (const auto value = parseEnum<E>(text)) return *value;
  throw InputError(std::string(what) + ": expected " + enumNameList<E>() + ", got '" + std::string(text) + "'");
}

}  // namespace catchopt
