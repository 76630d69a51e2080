#include "catchopt/experiments/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {

// Sweeps larger than this are almost surely a typo in a range.
constexpr long long kMaxCells = 10'000'000;

std::string formatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

ParameterValue scalarValue(const YamlReader& node) {
  const std::string text = node.asString();
  // YAML's own spellings of non-finite numbers, which std::stod does not read.
  for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", "+.inf"}) {
    if (text == special) node.fail("", "expected a finite number, got " + quotedText(text));
  }
  std::size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size()) {
      if (!std::isfinite(value)) node.fail("", "expected a finite number, got " + quotedText(text));
      return value;
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
    node.fail("", "number out of range: " + quotedText(text));
  }
  return text;
}

std::vector<ParameterValue> generatedValues(const YamlReader& node) {
  const std::vector<std::string> keys = node.keys();
  if (keys.size() != 1) node.fail("", "expected one of range, linspace, logspace");
  const std::string kind = keys.front();
  const std::vector<double> args = node.getDoubles(kind);
  if (args.size() != 3) node.fail(kind, "expected [from, to, " + std::string(kind == "range" ? "step]" : "count]"));
  std::vector<ParameterValue> values;
  if (kind == "range") {
    const double from = args[0], to = args[1], step = args[2];
    if (step == 0.0 || (to - from) * step < 0.0) node.fail(kind, "step must be non-zero and point from 'from' to 'to'");
    const double count = std::floor((to - from) / step + 1e-9) + 1.0;
    if (count > kMaxCells) node.fail(kind, "too many values");
    for (long long k = 0; k < static_cast<long long>(count); ++k) values.emplace_back(from + static_cast<double>(k) * step);
  } else if (kind == "linspace" || kind == "logspace") {
    const double count = args[2];
    if (count < 1.0 || count != std::floor(count) || count > kMaxCells) node.fail(kind, "count must be a whole number >= 1");
    const bool log = kind == "logspace";
    if (log && (args[0] <= 0.0 || args[1] <= 0.0)) node.fail(kind, "logspace needs from > 0 and to > 0");
    const double a = log ? std::log10(args[0]) : args[0];
    const double b = log ? std::log10(args[1]) : args[1];
    const int n = static_cast<int>(count);
    for (int k = 0; k < n; ++k) {
      const double t = n == 1 ? 0.0 : static_cast<double>(k) / (n - 1);
      const double v = a + t * (b - a);
      values.emplace_back(log ? std::pow(10.0, v) : v);
    }
  } else {
    node.fail(kind, "unknown generator (use range, linspace or logspace)");
  }
  return values;
}

}  // namespace

std::string Cell::key() const {
  std::vector<std::pair<std::string, ParameterValue>> sorted = values;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out;
  for (const auto& [name, value] : sorted) {
    if (!out.empty()) out += ';';
    out += name + '=';
    out += std::holds_alternative<double>(value) ? formatNumber(std::get<double>(value)) : std::get<std::string>(value);
  }
  return out;
}

std::string Cell::toJson() const {
  // nlohmann escapes every control character, so a swept string never makes
  // the stored text invalid JSON; ordered_json keeps the file's order.
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [name, value] : values) {
    if (std::holds_alternative<double>(value)) {
      const double number = std::get<double>(value);
      // Whole numbers as integers, as the YAML wrote them (N: 30, not 30.0).
      if (number == std::floor(number) && std::fabs(number) < 1e15) {
        out[name] = static_cast<long long>(number);
      } else {
        out[name] = number;
      }
    } else {
      out[name] = std::get<std::string>(value);
    }
  }
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

const ParameterValue* Cell::find(const std::string& name) const {
  for (const auto& [known, value] : values) {
    if (known == name) return &value;
  }
  return nullptr;
}

long long SweepSpec::cellCount() const {
  if (parameters.empty()) return 0;
  if (zip) return static_cast<long long>(parameters.front().values.size());
  // Saturates instead of wrapping: 2^64 cells must read as too many, not as 0.
  long long count = 1;
  for (const auto& parameter : parameters) {
    if (__builtin_mul_overflow(count, static_cast<long long>(parameter.values.size()), &count)) {
      return std::numeric_limits<long long>::max();
    }
  }
  return count;
}

std::vector<Cell> SweepSpec::cells() const {
  const long long count = cellCount();
  std::vector<Cell> out;
  out.reserve(static_cast<std::size_t>(count));
  for (long long index = 0; index < count; ++index) {
    Cell cell;
    cell.index = static_cast<int>(index);
    long long rest = index;
    cell.values.resize(parameters.size());
    // Mixed-radix decomposition: the last parameter varies fastest.
    for (std::size_t p = parameters.size(); p-- > 0;) {
      const auto& values = parameters[p].values;
      const std::size_t pick = zip ? static_cast<std::size_t>(index) : static_cast<std::size_t>(rest % static_cast<long long>(values.size()));
      if (!zip) rest /= static_cast<long long>(values.size());
      cell.values[p] = {parameters[p].name, values[pick]};
    }
    const bool excluded = std::any_of(excludes.begin(), excludes.end(), [&](const auto& rule) {
      return std::all_of(rule.begin(), rule.end(), [&](const auto& pair) {
        const ParameterValue* value = cell.find(pair.first);
        return value != nullptr && *value == pair.second;
      });
    });
    if (excluded) continue;
    cell.index = static_cast<int>(out.size());
    out.push_back(std::move(cell));
  }
  return out;
}

SweepSpec parseSweepSpec(const std::string& yaml_text, const std::string& source_path) {
  const std::string folder = std::filesystem::path(source_path).parent_path().string();
  const ConfigDocument document = parseConfig(yaml_text, source_path, folder.empty() ? "." : folder);
  document.require({"sweep"}, "sweep");
  const YamlReader sweep = document.section("sweep");
  sweep.rejectUnknownKeys(keyNames(sweepConfigKeys(), "sweep"));

  SweepSpec spec;
  spec.source_path = source_path;
  spec.source_text = yaml_text;
  // The base scenario: another file, relative to this one, or this file's own sections.
  spec.scenario_path = sweep.has("scenario") ? pathFromConfig(document.baseDir(), sweep.getString("scenario"))
                                             : source_path;

  const std::string combine = sweep.optionalString("combine").value_or("product");
  if (combine != "product" && combine != "zip") sweep.fail("combine", "expected product or zip, got " + quotedText(combine));
  spec.zip = combine == "zip";

  const YamlReader parameters = sweep.child("parameters");
  for (const std::string& name : parameters.keys()) {
    const YamlReader node = parameters.at(name);
    Parameter parameter{name, {}};
    if (node.isSequence()) {
      for (const YamlReader& element : node.elements()) parameter.values.push_back(scalarValue(element));
    } else if (node.isMap()) {
      parameter.values = generatedValues(node);
    } else {
      parameter.values.push_back(scalarValue(node));
    }
    if (parameter.values.empty()) parameters.fail(name, "empty list of values");
    spec.parameters.push_back(std::move(parameter));
  }
  if (spec.parameters.empty()) parameters.fail("", "no parameters to sweep");
  if (spec.zip) {
    for (const auto& parameter : spec.parameters) {
      if (parameter.values.size() != spec.parameters.front().values.size()) {
        parameters.fail(parameter.name, "combine: zip needs lists of one length (" +
                                            std::to_string(spec.parameters.front().values.size()) + " for " +
                                            spec.parameters.front().name + ", " +
                                            std::to_string(parameter.values.size()) + " here)");
      }
    }
  }
  if (sweep.has("exclude")) {
    for (const YamlReader& rule : sweep.at("exclude").elements()) {
      if (!rule.isMap()) rule.fail("", "expected a map of parameter: value");
      std::vector<std::pair<std::string, ParameterValue>> pairs;
      for (const std::string& name : rule.keys()) {
        const bool known = std::any_of(spec.parameters.begin(), spec.parameters.end(),
                                       [&](const Parameter& p) { return p.name == name; });
        if (!known) rule.fail(name, "not a swept parameter");
        pairs.emplace_back(name, scalarValue(rule.at(name)));
      }
      spec.excludes.push_back(std::move(pairs));
    }
  }
  const std::string store = sweep.optionalString("store").value_or("summary");
  if (store == "summary") {
    spec.store = StoreLevel::kSummary;
  } else if (store == "profiles") {
    spec.store = StoreLevel::kProfiles;
  } else if (store == "trajectory") {
    spec.store = StoreLevel::kTrajectory;
  } else {
    sweep.fail("store", "expected summary, profiles or trajectory, got '" + store + "'");
  }
  if (sweep.has("sample_rate")) {
    if (spec.store != StoreLevel::kTrajectory) sweep.fail("sample_rate", "only with store: trajectory");
    spec.sample_rate = sweep.getDouble("sample_rate");
    if (!(spec.sample_rate > 0.0) || !std::isfinite(spec.sample_rate)) sweep.fail("sample_rate", "expected a finite number > 0");
  }
  if (spec.cellCount() > kMaxCells) sweep.fail("parameters", "more than the limit of " + std::to_string(kMaxCells) +
                                                                 " cells (split the sweep into several files)");
  return spec;
}

SweepSpec loadSweepSpec(const std::string& path) { return parseSweepSpec(readTextFile(path), path); }

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_index = 0, used_count = 0;
    shard.index = std::stoi(text.substr(0, slash), &used_index);
    shard.count = std::stoi(text.substr(slash + 1), &used_count);
    if (used_index != slash || used_count != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--shard: expected i/n (for example 2/8), got " + quotedText(text));
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw InputError("--shard: need 1 <= i <= n, got " + quotedText(text));
  }
  return shard;
}

const std::vector<ConfigKey>& sweepConfigKeys() {
  static const std::vector<ConfigKey> keys = {
      {"sweep", "map", "none", "", "a parameter sweep: every cell is the base scenario with some keys set"},
      {"sweep.scenario", "string", "this file", "",
       "the base scenario file, relative to this file; left out: this file's own robot, path, problem ... sections"},
      {"sweep.combine", "string", "product", "", "product (every combination, the last parameter fastest) or zip"},
      {"sweep.parameters", "map of name: values", "required", "",
       "key path (problem keys by their short name, e.g. N) -> a list, or {range: [from, to, step]}, "
       "{linspace: [from, to, count]}, {logspace: [from, to, count]}"},
      {"sweep.exclude", "list of maps", "[]", "", "cells to drop: each {name: value, ...} drops the cells that match it all"},
      {"sweep.store", "string", "summary", "",
       "summary (figures only), profiles (also each cell's s, b, a, tau arrays in the profiles table) or trajectory "
       "(also the motion resampled in time); read back by catchopt export --profiles"},
      {"sweep.sample_rate", "number", "1000", "Hz", "store: trajectory: samples per second of the stored motion"},
  };
  return keys;
}

}  // namespace catchopt::experiments
