#include "catchopt/experiments/calibration_study.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// The scenario with its torque limits scaled by alpha (the energy's
// normalization follows, since it divides by the scenario's tau_max).
Scenario scaled(const Scenario& base, double alpha) {
  Scenario scenario = base;
  scenario.settings.tau_min = alpha * base.settings.tau_min;
  scenario.settings.tau_max = alpha * base.settings.tau_max;
  scenario.torque_limit_rule = base.torque_limit_rule + " x " + numberText(alpha);
  return scenario;
}

std::string verdictOf(const nlohmann::json& summary) {
  const auto found = summary.find("oracle_feasible");
  if (found == summary.end() || !found->is_boolean()) return "undecided";
  return found->get<bool>() ? "feasible" : "infeasible";
}

// A solve of the study, stored: (scenario, step, alpha, options) -> record.
using Recorder = std::function<StudyRecord(const Scenario&, const std::string&, double, const ScenarioRunOptions&)>;

struct Bracket {
  double low = 0.0, t_low = kInf, high = 0.0, t_high = kInf;
  std::string message;  ///< why there is none ("" when bracketed)
};

// T(alpha) is non-increasing and +inf below the least feasible scale. The
// ladder alpha = 2^k gives the first scale (from below) whose T is at or
// below the target and the one before it; when that one is infeasible, the
// feasibility boundary is bisected until a feasible scale above the target
// is found (or T jumps past the target there: no root).
Bracket bracketTarget(const std::function<double(double, const std::string&)>& duration, const CalibrationSpec& spec,
                      double target) {
  Bracket b;
  for (int k = spec.ladder_min; k <= spec.ladder_max; ++k) {
    const double alpha = std::ldexp(1.0, k);
    const double t = duration(alpha, "ladder");
    if (t <= target) {
      b.high = alpha, b.t_high = t;
      break;
    }
    b.low = alpha, b.t_low = t;
  }
  if (b.high == 0.0) {
    b.message = "T stays above the target up to alpha = 2^" + std::to_string(spec.ladder_max) + " (T = " +
                numberText(b.t_low) + " s): the speed limits or the path, not the torque limits, bound it";
    return b;
  }
  if (b.low == 0.0) {
    b.message = "T is below the target already at alpha = 2^" + std::to_string(spec.ladder_min);
    return b;
  }
  for (int k = 0; k < 60 && !std::isfinite(b.t_low) && b.high - b.low > 1e-12 * b.high; ++k) {
    const double mid = 0.5 * (b.low + b.high);
    const double t = duration(mid, "boundary");
    if (!std::isfinite(t)) {
      b.low = mid;
    } else if (t <= target) {
      b.high = mid, b.t_high = t;
    } else {
      b.low = mid, b.t_low = t;
    }
  }
  if (!std::isfinite(b.t_low)) {
    b.message = "no feasible alpha gives T above the target: the least feasible scale " + numberText(b.high) +
                " already gives T = " + numberText(b.t_high) + " s";
  }
  return b;
}

// With alpha fixed: the re-solve, the energy optimum (T_catch left out) and
// the exact verdicts (T_catch as the base has it, the ball's).
void predictAtAlpha(const Scenario& base, const CalibrationSpec& spec, const Recorder& record, CalibrationCase& out) {
  ScenarioRunOptions quiet;
  quiet.with_oracle = false;
  Scenario at = scaled(base, out.alpha);
  at.solver = spec.check_solver;
  at.settings.t_catch.reset();
  at.settings.objective = PathObjective::kTime;
  const StudyRecord& resolve = record(at, "resolve", out.alpha, quiet);
  out.resolve_status = resolve.status;
  out.resolve_duration = studyNumber(resolve.result, "duration_s", kNaN);
  out.time_energy = studyNumber(resolve.result, "energy", kNaN);
  at.settings.objective = PathObjective::kEnergy;
  const StudyRecord& energy = record(at, "energy", out.alpha, quiet);
  out.energy_status = energy.status;
  out.energy_duration = studyNumber(energy.result, "duration_s", kNaN);
  out.energy_energy = studyNumber(energy.result, "energy", kNaN);

  ScenarioRunOptions oracle;
  oracle.with_oracle = true;
  const auto verdict = [&](const std::string& key, int n, double b_init) {
    Scenario scenario = scaled(base, out.alpha);  // T_catch as the base has it (the ball's)
    scenario.solver = "reachability";
    scenario.settings.objective = PathObjective::kTime;
    scenario.settings.num_points = n;
    scenario.settings.b_init = b_init;
    const StudyRecord& r = record(scenario, "verdict", out.alpha, oracle);
    out.verdicts[key] = verdictOf(r.result);
    out.least_durations[key] = studyNumber(r.result, "oracle_min_duration_s", kNaN);
  };
  for (const int n : spec.feasibility_grids) verdict(feasibilityKey("N", n), n, base.settings.b_init);
  for (const double b : spec.feasibility_b_init) verdict(feasibilityKey("b_init", b), base.settings.num_points, b);
}
}  // namespace

std::string feasibilityKey(const std::string& name, double value) { return name + "=" + numberText(value); }

bool CalibrationSpec::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (scenario.empty()) return fail("scenario: the ball scenario file is needed");
  if (torque_limits.empty()) return fail("torque_limits: at least one set");
  if (problems.empty()) return fail("problems: defaults and/or report");
  for (const std::string& problem : problems) {
    if (problem != "defaults" && problem != "report") return fail("problems: expected defaults or report, got " + problem);
  }
  if (!(report.time_optimal_duration > 0.0)) return fail("target_duration must be > 0");
  if (!(duration_tolerance > 0.0)) return fail("duration_tolerance must be > 0");
  if (ladder_min >= ladder_max) return fail("ladder_min must be below ladder_max");
  if (curve_points < 0 || curve_points == 1) return fail("curve_points must be 0 or >= 2");
  for (const int n : feasibility_grids) {
    if (n < 2) return fail("feasibility_grids: N >= 2");
  }
  for (const double b : feasibility_b_init) {
    if (!(b >= 0.0)) return fail("feasibility_b_init: b_init >= 0");
  }
  return true;
}

CalibrationSpec loadCalibrationSpec(const std::string& path) {
  const YamlReader root = YamlReader::fromFile(path);
  root.rejectUnknownKeys({"description", "calibration"});
  const YamlReader section = root.child("calibration");
  section.rejectUnknownKeys({"scenario", "torque_limits", "problems", "target_duration", "solver", "check_solver",
                             "duration_tolerance", "ladder", "curve_points", "feasibility_grids", "feasibility_b_init"});
  CalibrationSpec spec;
  spec.source = path;
  spec.description = root.optionalString("description").value_or("");
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  spec.scenario = (folder / section.getString("scenario")).lexically_normal().string();
  const auto strings = [&](const std::string& key) {
    std::vector<std::string> values;
    for (const YamlReader& element : section.at(key).elements()) values.push_back(element.asString());
    return values;
  };
  if (section.has("torque_limits")) spec.torque_limits = strings("torque_limits");
  if (section.has("problems")) spec.problems = strings("problems");
  spec.report.time_optimal_duration = section.optionalDouble("target_duration").value_or(spec.report.time_optimal_duration);
  spec.solver = section.optionalString("solver").value_or(spec.solver);
  spec.check_solver = section.optionalString("check_solver").value_or(spec.check_solver);
  spec.duration_tolerance = section.optionalDouble("duration_tolerance").value_or(spec.duration_tolerance);
  if (const auto ladder = section.optionalDoubles("ladder")) {
    if (ladder->size() != 2) section.fail("ladder", "expected [k_min, k_max] (alpha = 2^k)");
    spec.ladder_min = static_cast<int>(std::lround((*ladder)[0]));
    spec.ladder_max = static_cast<int>(std::lround((*ladder)[1]));
  }
  spec.curve_points = section.optionalInt("curve_points").value_or(spec.curve_points);
  if (const auto grids = section.optionalDoubles("feasibility_grids")) {
    spec.feasibility_grids.clear();
    for (const double n : *grids) spec.feasibility_grids.push_back(static_cast<int>(std::lround(n)));
  }
  spec.feasibility_b_init = section.optionalDoubles("feasibility_b_init").value_or(spec.feasibility_b_init);
  if (std::string error; !spec.IsValid(&error)) throw InputError(path + ": calibration: " + error);
  return spec;
}

CalibrationCase calibrateTorqueScale(const Scenario& given, const std::string& problem, const CalibrationSpec& spec,
                                     std::vector<StudyRecord>& records) {
  Scenario base = given;
  if (base.settings.tau_max.size() == 0) {
    // "peak" leaves the limits to the problem builder (the URDF's effort
    // limits); written out here so that they can be scaled.
    base.settings.tau_max = loadUrdf(base.robot_path).effort_limit;
    base.settings.tau_min = -base.settings.tau_max;
  }
  CalibrationCase out;
  out.problem = problem;
  out.torque_limits = base.torque_limit_rule;
  out.base_tau_max.assign(base.settings.tau_max.data(), base.settings.tau_max.data() + base.settings.tau_max.size());
  out.ball_t_catch = base.ball ? base.ball->t_catch : kNaN;
  const double target = spec.report.time_optimal_duration;
  ScenarioRunOptions quiet;
  quiet.with_oracle = false;
  const auto record = [&](const Scenario& scenario, const std::string& step, double alpha, const ScenarioRunOptions& options) {
    nlohmann::json parameters = {{"problem", problem}, {"torque_limits", out.torque_limits}, {"alpha", alpha}, {"step", step}};
    std::string label = out.label() + ";" + step + ";" + scenario.solver + ";alpha=" + numberText(alpha);
    label += ";N=" + std::to_string(scenario.settings.num_points) + ";b_init=" + numberText(scenario.settings.b_init);
    records.push_back(solveStudyCell(scenario, label, parameters, options));
    return records.back();
  };
  // T(alpha) of the time optimum, T_catch left out; +inf where infeasible.
  const auto duration = [&](double alpha, const std::string& step) {
    Scenario scenario = scaled(base, alpha);
    scenario.solver = spec.solver;
    scenario.settings.objective = PathObjective::kTime;
    scenario.settings.t_catch.reset();
    ++out.evaluations;
    const StudyRecord& r = record(scenario, step + " " + std::to_string(out.evaluations), alpha, quiet);
    return r.status == "optimal" ? studyNumber(r.result, "duration_s", kInf) : kInf;
  };

  const Bracket bracket = bracketTarget(duration, spec, target);
  if (!bracket.message.empty()) {
    out.message = bracket.message;
    return out;
  }
  const double low = bracket.low, t_low = bracket.t_low, high = bracket.high, t_high = bracket.t_high;
  out.bracket_low = low;
  out.bracket_high = high;
  RootFindingOptions options;
  options.f_tolerance = spec.duration_tolerance;
  options.x_tolerance_relative = 1e-12;
  const RootResult root = findBracketedRoot([&](double alpha) { return duration(alpha, "brent") - target; }, low, high,
                                            t_low - target, t_high - target, options);
  out.found = root.converged;
  out.alpha = root.x;
  out.duration = root.fx + target;
  if (!root.converged) out.message = "Brent's method did not converge";

  for (int k = 0; k < spec.curve_points && out.found; ++k) {
    (void)duration(0.5 * out.alpha * std::pow(8.0, k / (spec.curve_points - 1.0)), "curve");
  }

  predictAtAlpha(base, spec, record, out);
  return out;
}

std::vector<CalibrationCase> runCalibrationStudy(const CalibrationSpec& spec, std::vector<StudyRecord>& records) {
  if (std::string error; !spec.IsValid(&error)) throw InputError(spec.source + ": calibration: " + error);
  std::vector<CalibrationCase> cases;
  for (const std::string& problem : spec.problems) {
    for (const std::string& limits : spec.torque_limits) {
      auto settings = problem == "report" ? reportProblemOverrides()
                                          : std::vector<std::pair<std::string, ParameterValue>>{};
      settings.emplace_back("torque_limits", ParameterValue(limits));
      cases.push_back(calibrateTorqueScale(loadScenarioWithOverrides(spec.scenario, settings), problem, spec, records));
    }
  }
  return cases;
}

}  // namespace catchopt::experiments
