// A catch study comparing controller variants on the same throws
// (catch_study_variants.hpp): the study file, the cells, the records.
#include "catchopt/experiments/catch_study_variants.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/enum_text.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/cell_identity.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {

bool isVariantName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

const CatchStudyVariant* findVariant(const CatchComparisonSpec& spec, const std::string& name) {
  for (const CatchStudyVariant& v : spec.variants)
    if (v.name == name) return &v;
  return nullptr;
}

CatchStudyVariant readVariant(const YamlReader& node) {
  node.rejectUnknownKeys({"name", "set"});
  CatchStudyVariant variant;
  variant.name = node.getString("name");
  if (const auto set = node.optionalChild("set")) {
    for (const std::string& key : set->keys()) {
      const YamlReader value = set->at(key);
      if (value.isMap() || value.isSequence()) set->fail(key, "expected a single value");
      variant.settings.push_back(key + "=" + value.asString());
    }
  }
  return variant;
}

}  // namespace

bool CatchComparisonSpec::IsValid(std::string* error) const {
  const auto fail = [error](const std::string& message) { return failValidation(error, "catch study: " + message); };
  if (!settings.IsValid(error)) return false;
  if (closed_loop.empty()) return fail("closed_loop: a closed-loop file is needed");
  if (variants.empty()) return fail("variants: at least one variant is needed");
  for (std::size_t k = 0; k < variants.size(); ++k) {
    if (!isVariantName(variants[k].name))
      return fail("variants: name '" + variants[k].name + "' must be 1-64 letters, digits, '_', '-' or '.'");
    for (std::size_t j = 0; j < k; ++j)
      if (variants[j].name == variants[k].name) return fail("variants: the name '" + variants[k].name + "' repeats");
  }
  for (const std::string* name : {&compare_first, &compare_second})
    if (!findVariant(*this, *name)) return fail("compare: '" + *name + "' is not a variant of the file");
  if (compare_first == compare_second) return fail("compare: two different variants are needed");
  return true;
}

CatchComparisonSpec parseCatchComparisonSpec(const std::string& text, const std::string& source) {
  const YamlReader root = YamlReader::fromString(text, source);
  root.rejectUnknownKeys({"description", "catch_study"});
  CatchComparisonSpec spec;
  spec.source = source;
  spec.source_text = text;
  spec.description = root.optionalString("description").value_or("");
  const YamlReader node = root.child("catch_study");
  node.rejectUnknownKeys({"closed_loop", "throws", "seed", "mismatch", "compare", "variants"});
  const std::filesystem::path folder = std::filesystem::absolute(source).parent_path();
  spec.closed_loop = (folder / node.getString("closed_loop")).lexically_normal().string();
  spec.settings.throws = node.optionalInt("throws").value_or(spec.settings.throws);
  const int seed = node.optionalInt("seed").value_or(1);
  if (seed < 0) node.fail("seed", "must be >= 0");
  spec.settings.seed = static_cast<std::uint64_t>(seed);
  spec.settings.mismatch = node.optionalDouble("mismatch").value_or(spec.settings.mismatch);
  if (node.has("compare")) {
    const std::vector<YamlReader> pair = node.at("compare").elements();
    if (pair.size() != 2) node.fail("compare", "expected two variant names, [first, second]");
    spec.compare_first = pair[0].asString();
    spec.compare_second = pair[1].asString();
  }
  for (const YamlReader& element : node.at("variants").elements()) spec.variants.push_back(readVariant(element));
  if (std::string error; !spec.IsValid(&error)) throw InputError(source + ": " + error);
  return spec;
}

CatchComparisonSpec loadCatchComparisonSpec(const std::string& path) {
  return parseCatchComparisonSpec(readTextFile(path), path);
}

CatchSimulationConfig variantConfig(const CatchComparisonSpec& spec, const CatchStudyVariant& variant) {
  try {
    const ConfigDocument document = loadConfigWithOverrides(spec.closed_loop, parseKeySettings(variant.settings));
    CatchSimulationConfig config = catchSimulationFromConfig(document);
    if (std::string error; !config.loop.IsValid(&error)) throw InputError(error);
    if (config.first_path || config.dq_start.size() || config.dq_end.size())
      throw InputError("the path must be the loop's cubic along the chord (path.kind cubic, tangent_factors [1, 1])");
    return config;
  } catch (const InputError& error) {
    throw InputError(spec.source + ": variant " + variant.name + ": " + error.what());
  }
}

nlohmann::json CatchRunRecord::toJson() const {
  return {{"status", status},
          {"variant", variant},
          {"throw", index},
          {"stage", stage},
          {"objective", objective},
          {"gamma", gamma},
          {"ran", ran},
          {"caught", caught},
          {"position_error_m", position_error_m},
          {"velocity_error", velocity_error},
          {"energy", energy},
          {"solves", solves},
          {"failed_solves", failed_solves},
          {"least_time_fallbacks", least_time_fallbacks},
          {"regenerations", regenerations},
          {"failure_causes", failure_causes},
          {"first_failure_cause", first_failure_cause},
          {"first_failure_t", first_failure_t},
          {"miss_cause", miss_cause},
          {"steps", steps},
          {"steps_over_sample_time", steps_over_sample_time},
          {"max_step_cpu_ms", max_step_cpu_ms},
          {"largest_step_cpu_ms", largest_step_cpu_ms}};
}

CatchRunRecord CatchRunRecord::fromJson(const nlohmann::json& j) {
  CatchRunRecord r;
  r.status = j.value("status", "solver_error");
  r.variant = j.value("variant", "");
  r.index = j.value("throw", 0);
  r.stage = j.value("stage", "");
  r.objective = j.value("objective", "");
  r.gamma = j.value("gamma", 0.0);
  r.ran = j.value("ran", false);
  r.caught = j.value("caught", false);
  r.position_error_m = j.value("position_error_m", 0.0);
  r.velocity_error = j.value("velocity_error", 0.0);
  r.energy = j.value("energy", 0.0);
  r.solves = j.value("solves", 0);
  r.failed_solves = j.value("failed_solves", 0);
  r.least_time_fallbacks = j.value("least_time_fallbacks", 0);
  r.regenerations = j.value("regenerations", 0);
  if (j.contains("failure_causes") && j["failure_causes"].is_object())
    r.failure_causes = j["failure_causes"].get<std::map<std::string, int>>();
  r.first_failure_cause = j.value("first_failure_cause", "");
  r.first_failure_t = j.value("first_failure_t", 0.0);
  r.miss_cause = j.value("miss_cause", "");
  r.steps = j.value("steps", 0L);
  r.steps_over_sample_time = j.value("steps_over_sample_time", 0);
  r.max_step_cpu_ms = j.value("max_step_cpu_ms", 0.0);
  if (j.contains("largest_step_cpu_ms") && j["largest_step_cpu_ms"].is_array()) {
    r.largest_step_cpu_ms = j["largest_step_cpu_ms"].get<std::vector<double>>();
    r.largest_steps_stored = true;
  }
  return r;
}

CatchRunRecord catchRunRecord(const std::string& variant, const CatchSimulationConfig& config,
                              const CatchStudyRecord& record, std::vector<double> step_cpu_ms) {
  const ClosedLoopSummary& s = record.summary;
  CatchRunRecord r;
  r.variant = variant;
  r.index = record.index;
  r.stage = std::string(toString(record.catchability.stage));
  r.objective = std::string(toString(config.loop.objective));
  r.gamma = config.loop.gamma;
  r.ran = record.ran;
  r.caught = record.ran && s.caught;
  r.status = !record.catchability.catchable ? "not_catchable" : r.caught ? "caught" : "missed";
  if (!record.ran) return r;
  r.position_error_m = s.catch_position_error_m;
  r.velocity_error = s.catch_velocity_error;
  r.energy = s.energy;
  r.solves = s.solves;
  r.failed_solves = s.failed_solves;
  r.least_time_fallbacks = s.least_time_fallbacks;
  r.regenerations = s.regenerations;
  r.failure_causes = s.failure_causes;
  r.first_failure_cause = s.first_failure_cause;
  r.first_failure_t = s.first_failure_cause.empty() ? 0.0 : s.first_failure_t;
  r.miss_cause = record.miss_cause;
  r.steps = record.steps;
  r.steps_over_sample_time = s.steps_over_sample_time;
  r.max_step_cpu_ms = s.max_step_cpu_ms;
  const std::size_t kept = std::min(step_cpu_ms.size(), kLargestStepsKept);
  std::partial_sort(step_cpu_ms.begin(), step_cpu_ms.begin() + static_cast<long>(kept), step_cpu_ms.end(),
                    std::greater<>());
  r.largest_step_cpu_ms.assign(step_cpu_ms.begin(), step_cpu_ms.begin() + static_cast<long>(kept));
  r.largest_steps_stored = true;
  return r;
}

namespace {

// The study's cells: throw-major (throw, then variant in file order), so a
// partial run holds whole throws for the paired comparison.
SweepSpec cellSpec(const CatchComparisonSpec& spec) {
  SweepSpec sweep;
  sweep.source_path = spec.source;
  sweep.source_text = spec.source_text;
  sweep.scenario_path = spec.closed_loop;
  Parameter throws{"throw", {}}, variants{"variant", {}};
  for (int i = 0; i < spec.settings.throws; ++i) throws.values.emplace_back(static_cast<double>(i));
  for (const CatchStudyVariant& v : spec.variants) variants.values.emplace_back(v.name);
  sweep.parameters = {throws, variants};
  return sweep;
}

struct CellOf {
  int index = 0;
  std::string variant;
};

CellOf cellOf(const Cell& cell) {
  CellOf of;
  if (const ParameterValue* t = cell.find("throw"); t && std::holds_alternative<double>(*t))
    of.index = static_cast<int>(std::get<double>(*t));
  if (const ParameterValue* v = cell.find("variant"); v && std::holds_alternative<std::string>(*v))
    of.variant = std::get<std::string>(*v);
  return of;
}

}  // namespace

CatchComparisonRun runCatchComparison(const CatchComparisonSpec& spec, const CatchComparisonOptions& options) {
  if (std::string error; !spec.IsValid(&error)) throw InputError(spec.source + ": " + error);
  // Every variant's loop is read (and refused, one line) before any cell runs.
  std::map<std::string, CatchSimulationConfig> configs;
  for (const CatchStudyVariant& v : spec.variants) configs.emplace(v.name, variantConfig(spec, v));
  const std::string study_hash = sha256Hex(spec.source_text);
  const std::string loop_hash = sha256Hex(readTextFile(spec.closed_loop));
  const SweepSpec sweep = cellSpec(spec);
  const CellInputs inputs = [&](const Cell& cell) {
    const CellOf of = cellOf(cell);
    const CatchStudyVariant* v = findVariant(spec, of.variant);
    // The robot's files too: an edited URDF under the same name must not
    // reuse a stored run.
    const auto config = configs.find(of.variant);
    return nlohmann::json{{"catch_study", study_hash},
                          {"closed_loop", loop_hash},
                          {"format", kResultFormatVersion},
                          {"variant", of.variant},
                          {"settings", v ? v->settings : std::vector<std::string>{}},
                          {"robot", config == configs.end() ? nlohmann::json() : robotIdentityJson(config->second.robot)},
                          {"throw", of.index}}
        .dump();
  };
  const CellRunner run_cell = [&](const Cell& cell) {
    const CellOf of = cellOf(cell);
    const CatchSimulationConfig& config = configs.at(of.variant);
    std::vector<double> step_cpu_ms;
    const CatchStudyRecord record =
        runCatchStudyThrow(config, spec.settings, of.index, studyThrow(spec.settings, of.index), &step_cpu_ms);
    return catchRunRecord(of.variant, config, record, std::move(step_cpu_ms)).toJson().dump();
  };
  SweepOptions sweep_options;
  sweep_options.out_dir = options.out_dir;
  sweep_options.jobs = options.jobs;
  sweep_options.resume = options.resume;
  sweep_options.progress = options.progress;
  sweep_options.result_statuses = {"caught", "missed", "not_catchable"};
  sweep_options.meta = {{"study", "catch_study"}, {"closed_loop_text", readTextFile(spec.closed_loop)}};
  CatchComparisonRun run;
  run.sweep = runSweep(sweep, sweep_options, run_cell, inputs);

  const ResultStore store(run.sweep.database, StoreMode::kReadOnly);
  for (const CellRecord& row : store.all()) {
    CatchRunRecord record = CatchRunRecord::fromJson(nlohmann::json::parse(row.result_json, nullptr, false));
    if (record.status == "solver_error") {  // its worker died or threw: keep which cell it was
      const auto parameters = nlohmann::json::parse(row.parameters_json, nullptr, false);
      record.variant = parameters.value("variant", "");
      record.index = static_cast<int>(parameters.value("throw", 0.0));
    }
    run.records.push_back(std::move(record));
  }
  run.comparison = compareCatchVariants(spec, run.records);
  return run;
}

}  // namespace catchopt::experiments
