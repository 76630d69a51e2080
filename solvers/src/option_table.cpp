// OptionRange and the help text of option tables (the template parts are in
// option_table.hpp).
#include "catchopt/solvers/option_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <sstream>

namespace catchopt {

std::string_view toString(OptionType type) {
  switch (type) {
    case OptionType::kDouble: return "double";
    case OptionType::kInt: return "int";
    case OptionType::kBool: return "bool";
    case OptionType::kString: return "string";
  }
  return "double";
}

bool OptionRange::contains(double value) const {
  const bool above = lower_open ? value > lower : value >= lower;
  const bool below = upper_open ? value < upper : value <= upper;
  return above && below;
}

bool OptionRange::contains(const std::string& value) const {
  return choices.empty() || std::find(choices.begin(), choices.end(), value) != choices.end();
}

std::string OptionRange::text() const {
  if (!choices.empty()) {
    std::string list;
    for (const std::string& choice : choices) list += (list.empty() ? "" : ", ") + choice;
    return "one of " + list;
  }
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  if (!has_lower && !has_upper) return "any";
  if (!has_upper) return std::string(lower_open ? "> " : ">= ") + optionText(lower);
  if (!has_lower) return std::string(upper_open ? "< " : "<= ") + optionText(upper);
  return std::string("in ") + (lower_open ? "(" : "[") + optionText(lower) + ", " + optionText(upper) +
         (upper_open ? ")" : "]");
}

OptionRange anyValue() { return {}; }

OptionRange positive() { return greaterThan(0.0); }

OptionRange nonNegative() { return atLeast(0.0); }

OptionRange atLeast(double lower) {
  OptionRange range;
  range.lower = lower;
  return range;
}

OptionRange greaterThan(double lower) {
  OptionRange range = atLeast(lower);
  range.lower_open = true;
  return range;
}

OptionRange closedInterval(double lower, double upper) {
  OptionRange range = atLeast(lower);
  range.upper = upper;
  return range;
}

OptionRange openInterval(double lower, double upper) {
  OptionRange range = closedInterval(lower, upper);
  range.lower_open = true;
  range.upper_open = true;
  return range;
}

OptionRange halfOpenInterval(double lower, double upper) {
  OptionRange range = closedInterval(lower, upper);
  range.upper_open = true;
  return range;
}

OptionRange oneOf(std::vector<std::string> choices) {
  OptionRange range;
  range.choices = std::move(choices);
  return range;
}

std::string shortestOptionText(double value) {
  // std::to_chars without a format is the shortest text that reads back exactly.
  std::array<char, 32> text{};
  const auto [end, error] = std::to_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc()) return optionText(value);
  return std::string(text.data(), end);
}

std::string optionsHelp(const std::vector<OptionInfo>& options) {
  std::ostringstream out;
  for (const OptionInfo& option : options) {
    out << option.key << " (" << toString(option.type) << ", default " << option.default_text;
    if (option.range_text != "any") out << ", " << option.range_text;
    out << "): " << option.doc << "\n";
  }
  return out.str();
}

}  // namespace catchopt
