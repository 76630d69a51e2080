#pragma once
// OptionTable: a backend's options described once, as data.
//
// Each backend keeps its Options struct with documented in-class defaults
// (as Ceres' Solver::Options) and states one table entry per field: the key
// used in YAML and on the command line, the field, its valid range and a
// one-line doc. The table alone then gives setOption(key, text), the options
// as text recorded in results, IsValid() and the help text, so no backend
// writes a parser, a printer or a range check by hand and the three can no
// longer disagree. Checks that involve two fields (e.g. Ceres' max_penalty >=
// initial_penalty) are stated as CrossChecks beside the entries.
//
// Text forms: doubles print with optionText() (17 digits, reads back to the
// same double), ints as integers, bools as true/false, strings as they are;
// parsing accepts what option_text.hpp accepts.

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/option_text.hpp"

namespace catchopt {

enum class OptionType { kDouble, kInt, kBool, kString };

/// "double", "int", "bool", "string".
std::string_view toString(OptionType type);

/// The values an option accepts: an interval for numbers (ends open or
/// closed, infinite ends allowed; a double must also be finite) or a list of
/// choices for strings. Build one with the helpers below.
struct OptionRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;
  std::vector<std::string> choices;  ///< strings only; empty: any text

  bool contains(double value) const;
  bool contains(int value) const { return contains(static_cast<double>(value)); }
  bool contains(bool) const { return true; }
  bool contains(const std::string& value) const;
  /// For messages and help: "> 0", ">= 0", "in [0, 12]", "in (0, 0.5)", "one of a, b", "any".
  std::string text() const;
};

OptionRange anyValue();
OptionRange positive();                                ///< (0, inf)
OptionRange nonNegative();                             ///< [0, inf)
OptionRange atLeast(double lower);                     ///< [lower, inf)
OptionRange greaterThan(double lower);                 ///< (lower, inf)
OptionRange closedInterval(double lower, double upper);  ///< [lower, upper]
OptionRange openInterval(double lower, double upper);    ///< (lower, upper)
OptionRange halfOpenInterval(double lower, double upper);  ///< [lower, upper)
OptionRange oneOf(std::vector<std::string> choices);

/// What help texts, the registry and `catchopt solvers` show of one option.
struct OptionInfo {
  std::string key;
  OptionType type = OptionType::kDouble;
  /// The default as text: for doubles the shortest text that reads back to
  /// the same double ("1e-06", where options() records 9.9999999999999995e-07).
  std::string default_text;
  std::string range_text;    ///< OptionRange::text()
  std::string doc;           ///< one line
};

/// The shortest decimal text that reads back to value (help texts; results keep optionText()).
std::string shortestOptionText(double value);

/// One line per option: "key (type, default D, range R): doc".
std::string optionsHelp(const std::vector<OptionInfo>& options);

namespace detail {
inline std::string valueText(double value) { return optionText(value); }
inline std::string valueText(int value) { return std::to_string(value); }
inline std::string valueText(bool value) { return value ? "true" : "false"; }
inline std::string valueText(const std::string& value) { return value; }

template <class T>
T parseValue(const std::string& backend, const std::string& key, const std::string& text) {
  if constexpr (std::is_same_v<T, double>) return parseOptionDouble(backend, key, text);
  if constexpr (std::is_same_v<T, int>) return parseOptionInt(backend, key, text);
  if constexpr (std::is_same_v<T, bool>) return parseOptionBool(backend, key, text);
  if constexpr (std::is_same_v<T, std::string>) return text;
}

template <class T>
constexpr OptionType typeOf() {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                    std::is_same_v<T, std::string>,
                "an option is a double, an int, a bool or a string");
  if constexpr (std::is_same_v<T, double>) return OptionType::kDouble;
  if constexpr (std::is_same_v<T, int>) return OptionType::kInt;
  if constexpr (std::is_same_v<T, bool>) return OptionType::kBool;
  return OptionType::kString;
}
}  // namespace detail

/// One option of Options: key, field, range, doc. The field is a member
/// pointer, or a member of a member (e.g. the reachability backend's
/// analysis.interval_tolerance) given as two pointers.
template <class Options>
struct OptionEntry {
  template <class T>
  OptionEntry(std::string key_, T Options::*member, OptionRange range_, std::string doc_)
      : key(std::move(key_)), range(std::move(range_)), doc(std::move(doc_)) {
    bind([member](auto& options) -> auto& { return options.*member; });
  }
  template <class Sub, class T>
  OptionEntry(std::string key_, Sub Options::*outer, T Sub::*inner, OptionRange range_, std::string doc_)
      : key(std::move(key_)), range(std::move(range_)), doc(std::move(doc_)) {
    bind([outer, inner](auto& options) -> auto& { return (options.*outer).*inner; });
  }

  std::string key;
  OptionRange range;
  std::string doc;
  OptionType type = OptionType::kDouble;
  std::function<std::string(const Options&)> read;  ///< the value as text
  /// Parses text into the field; throws InputError naming backend, key and value.
  std::function<void(Options&, const std::string& backend, const std::string& text)> write;
  std::function<bool(const Options&)> in_range;

 private:
  // access(options) is the field, const or not as options is.
  template <class Access>
  void bind(Access access) {
    using T = std::remove_cvref_t<decltype(access(std::declval<Options&>()))>;
    type = detail::typeOf<T>();
    read = [access](const Options& options) { return detail::valueText(access(options)); };
    write = [access, key = key](Options& options, const std::string& backend, const std::string& text) {
      access(options) = detail::parseValue<T>(backend, key, text);
    };
    in_range = [access, range = range](const Options& options) {
      const T& value = access(options);
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(value)) return false;
      }
      return range.contains(value);
    };
  }
};

/// A rule that involves more than one field, e.g. "max_penalty >= initial_penalty".
template <class Options>
struct CrossCheck {
  std::string rule;                          ///< the rule as the message states it
  std::function<bool(const Options&)> holds;
};

template <class Options>
class OptionTable {
 public:
  OptionTable(std::string backend, std::vector<OptionEntry<Options>> entries,
              std::vector<CrossCheck<Options>> cross_checks = {})
      : backend_(std::move(backend)), entries_(std::move(entries)), cross_checks_(std::move(cross_checks)) {}

  const std::string& backend() const { return backend_; }
  const std::vector<OptionEntry<Options>>& entries() const { return entries_; }

  /// Sets key from text. Throws InputError for an unknown key (listing the
  /// known ones) or a value that does not parse, is out of range or breaks a
  /// cross check; options is then unchanged.
  void set(Options& options, const std::string& key, const std::string& text) const {
    const OptionEntry<Options>& entry = find(key);
    Options next = options;
    entry.write(next, backend_, text);
    if (!entry.in_range(next)) badValue(key, text, "expected " + entry.range.text());
    for (const CrossCheck<Options>& check : cross_checks_) {
      if (!check.holds(next)) badValue(key, text, "needs " + check.rule);
    }
    options = std::move(next);
  }

  /// Every option as text, key -> value; reads back through set() to the same options.
  std::map<std::string, std::string> text(const Options& options) const {
    std::map<std::string, std::string> values;
    for (const OptionEntry<Options>& entry : entries_) values[entry.key] = entry.read(options);
    return values;
  }

  /// True if every field is in its range and every cross check holds;
  /// otherwise false and, if error is given, one line saying which.
  bool isValid(const Options& options, std::string* error) const {
    const auto fail = [error](std::string_view message) { return failValidation(error, message); };
    for (const OptionEntry<Options>& entry : entries_) {
      if (!entry.in_range(options)) {
        return fail(entry.key + " must be " + entry.range.text() + " (is " + entry.read(options) + ")");
      }
    }
    for (const CrossCheck<Options>& check : cross_checks_) {
      if (!check.holds(options)) return fail("needs " + check.rule);
    }
    return true;
  }

  /// Key, type, default (from a default-constructed Options), range and doc of every option.
  std::vector<OptionInfo> describe() const {
    const Options defaults{};
    std::vector<OptionInfo> infos;
    for (const OptionEntry<Options>& entry : entries_) {
      std::string text = entry.read(defaults);
      if (entry.type == OptionType::kDouble) text = shortestOptionText(std::stod(text));
      infos.push_back({entry.key, entry.type, text, entry.range.text(), entry.doc});
    }
    return infos;
  }

 private:
  const OptionEntry<Options>& find(const std::string& key) const {
    for (const OptionEntry<Options>& entry : entries_) {
      if (entry.key == key) return entry;
    }
    std::string known;
    for (const OptionEntry<Options>& entry : entries_) known += (known.empty() ? "" : ", ") + entry.key;
    throw InputError("unknown " + backend_ + " option '" + key + "' (known: " + known + ")");
  }

  [[noreturn]] void badValue(const std::string& key, const std::string& text, const std::string& why) const {
    throw InputError(backend_ + " option '" + key + "': bad value '" + text + "' (" + why + ")");
  }

  std::string backend_;
  std::vector<OptionEntry<Options>> entries_;
  std::vector<CrossCheck<Options>> cross_checks_;
};

/// The base of a backend's Options struct O, which declares
/// `static const OptionTable<O>& table();`: IsValid checks O against it.
template <class O>
struct TableOptions {
  bool IsValid(std::string* error) const { return O::table().isValid(static_cast<const O&>(*this), error); }
};

}  // namespace catchopt
