#include "catchopt/experiments/pareto_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

ParetoPoint pointOf(const StudyRecord& record, const std::string& method, double parameter) {
  ParetoPoint point;
  point.method = method;
  point.parameter = parameter;
  point.status = record.status;
  point.duration = studyNumber(record.result, "duration_s", kNaN);
  point.energy = studyNumber(record.result, "energy", kNaN);
  return point;
}

bool optimal(const ParetoPoint& point) { return point.status == "optimal"; }
}  // namespace

bool ParetoStudySpec::IsValid(std::string* error) const {
  const auto fail = [error](std::string_view message) { return failValidation(error, message); };
  if (scenarios.empty()) return fail("scenarios: at least one scenario file");
  if (torque_limits.empty()) return fail("torque_limits: at least one set");
  if (discretizations.empty()) return fail("discretizations: at least one");
  if (!(gamma_min > 0.0) || !(gamma_max > gamma_min)) return fail("gamma_min must be > 0 and below gamma_max");
  if (gamma_count < 2) return fail("gamma_count must be >= 2");
  if (epsilon_count < 1) return fail("epsilon_count must be >= 1");
  for (const double gamma : check_gammas) {
    if (!(gamma > 0.0)) return fail("check_gammas must be > 0");
  }
  if (solver.empty() || check_solver.empty()) return fail("solver and check_solver are needed");
  return true;
}

ParetoStudySpec loadParetoStudySpec(const std::string& path) {
  const YamlReader root = YamlReader::fromFile(path);
  root.rejectUnknownKeys({"description", "pareto"});
  const YamlReader section = root.child("pareto");
  section.rejectUnknownKeys({"scenarios", "torque_limits", "discretizations", "gamma_min", "gamma_max", "gamma_count",
                             "epsilon_count", "solver", "check_solver", "check_gammas"});
  ParetoStudySpec spec;
  spec.source = path;
  spec.description = root.optionalString("description").value_or("");
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  const auto strings = [&](const std::string& key) {
    std::vector<std::string> values;
    for (const YamlReader& element : section.at(key).elements()) values.push_back(element.asString());
    return values;
  };
  for (const std::string& file : strings("scenarios")) spec.scenarios.push_back((folder / file).lexically_normal().string());
  if (section.has("torque_limits")) spec.torque_limits = strings("torque_limits");
  if (section.has("discretizations")) {
    spec.discretizations.clear();
    for (const std::string& name : strings("discretizations")) {
      spec.discretizations.push_back(parseEnumOrThrow<Discretization>(name, section.path() + ".discretizations"));
    }
  }
  spec.gamma_min = section.optionalDouble("gamma_min").value_or(spec.gamma_min);
  spec.gamma_max = section.optionalDouble("gamma_max").value_or(spec.gamma_max);
  spec.gamma_count = section.optionalInt("gamma_count").value_or(spec.gamma_count);
  spec.epsilon_count = section.optionalInt("epsilon_count").value_or(spec.epsilon_count);
  spec.solver = section.optionalString("solver").value_or(spec.solver);
  spec.check_solver = section.optionalString("check_solver").value_or(spec.check_solver);
  spec.check_gammas = section.optionalDoubles("check_gammas").value_or(spec.check_gammas);
  if (std::string error; !spec.IsValid(&error)) throw InputError(path + ": pareto: " + error);
  return spec;
}

double ParetoCheck::relativeGap() const {
  return std::abs(check_objective - objective) / std::max(1e-12, std::abs(objective));
}

std::string ParetoFront::label() const {
  return scenario + ";" + torque_limits + ";" + std::string(toString(discretization));
}

ParetoFront computeParetoFront(const Scenario& base, const std::string& scenario_name, const ParetoStudySpec& spec,
                               std::vector<StudyRecord>& records) {
  ParetoFront front;
  front.scenario = scenario_name;
  front.torque_limits = base.torque_limit_rule;
  front.discretization = base.settings.discretization;
  if (base.ball) front.ball_t_catch = base.ball->t_catch;
  ScenarioRunOptions run_options;
  run_options.with_oracle = false;
  const nlohmann::json parameters = {{"scenario", scenario_name}, {"torque_limits", front.torque_limits}};
  // One solve of the front: T_catch left out unless given.
  const auto solve = [&](const std::string& solver, PathObjective objective, double gamma, double t_catch,
                         const std::string& method) {
    Scenario scenario = base;
    scenario.solver = solver;
    scenario.settings.objective = objective;
    scenario.settings.gamma = gamma;
    scenario.settings.t_catch = t_catch > 0.0 ? std::optional<double>(t_catch) : std::nullopt;
    std::string label = front.label() + ";" + solver + ";" + method;
    if (method == "gamma") label += "=" + numberText(gamma);
    if (method == "epsilon") label += "=" + numberText(t_catch);
    nlohmann::json cell = parameters;
    cell["method"] = method;
    records.push_back(solveStudyCell(scenario, label, cell, run_options));
    return records.back();
  };
  const StudyRecord time = solve(spec.solver, PathObjective::kTime, 1.0, 0.0, "time");
  const StudyRecord energy = solve(spec.solver, PathObjective::kEnergy, 1.0, 0.0, "energy");
  front.time_optimal = pointOf(time, "time", 0.0);
  front.energy_optimal = pointOf(energy, "energy", 0.0);
  for (int k = 0; k < spec.gamma_count; ++k) {
    const double gamma = spec.gamma_min * std::pow(spec.gamma_max / spec.gamma_min, k / (spec.gamma_count - 1.0));
    front.gamma.push_back(pointOf(solve(spec.solver, PathObjective::kTimeEnergy, gamma, 0.0, "gamma"), "gamma", gamma));
  }
  if (optimal(front.time_optimal) && optimal(front.energy_optimal)) {
    const double t_min = front.time_optimal.duration, t_energy = front.energy_optimal.duration;
    for (int k = 1; k <= spec.epsilon_count; ++k) {
      const double t_catch = t_min + (t_energy - t_min) * k / (spec.epsilon_count + 1.0);
      front.epsilon.push_back(
          pointOf(solve(spec.solver, PathObjective::kEnergy, 1.0, t_catch, "epsilon"), "epsilon", t_catch));
    }
  }
  // The check solver on the ends and a few weights: same objective value.
  const auto check = [&](const StudyRecord& reference, PathObjective objective, double gamma, const std::string& method) {
    const StudyRecord other = solve(spec.check_solver, objective, gamma, 0.0, method);
    ParetoCheck c;
    c.method = method;
    c.parameter = method == "gamma" ? gamma : 0.0;
    c.status = other.status;
    c.objective = studyNumber(reference.result, "objective_value", kNaN);
    c.check_objective = studyNumber(other.result, "objective_value", kNaN);
    front.checks.push_back(c);
  };
  check(time, PathObjective::kTime, 1.0, "time");
  check(energy, PathObjective::kEnergy, 1.0, "energy");
  for (const double gamma : spec.check_gammas) {
    const std::string label = front.label() + ";" + spec.solver + ";gamma=" + numberText(gamma);
    const auto found = std::find_if(records.begin(), records.end(), [&](const StudyRecord& r) { return r.label == label; });
    if (found != records.end()) {
      check(*found, PathObjective::kTimeEnergy, gamma, "gamma");
    } else {
      check(solve(spec.solver, PathObjective::kTimeEnergy, gamma, 0.0, "gamma"), PathObjective::kTimeEnergy, gamma, "gamma");
    }
  }
  analyzeParetoFront(front);
  return front;
}

void analyzeParetoFront(ParetoFront& front) {
  const ParetoPoint& t_end = front.time_optimal;
  const ParetoPoint& e_end = front.energy_optimal;
  front.complete = optimal(t_end) && optimal(e_end) &&
                   std::all_of(front.gamma.begin(), front.gamma.end(), optimal) &&
                   std::all_of(front.epsilon.begin(), front.epsilon.end(), optimal);
  front.max_check_gap = 0.0;
  for (const ParetoCheck& c : front.checks) {
    // A check that did not end optimal (or gives no objective) is no agreement.
    const double gap = c.status == "optimal" ? c.relativeGap() : kNaN;
    front.max_check_gap = std::isfinite(gap) ? std::max(front.max_check_gap, gap) : std::numeric_limits<double>::infinity();
    if (!std::isfinite(gap)) break;
  }
  if (!optimal(t_end) || !optimal(e_end)) return;
  const double t_span = std::max(1e-12, e_end.duration - t_end.duration);
  const double e_span = std::max(1e-12, t_end.energy - e_end.energy);
  const auto x = [&](const ParetoPoint& p) { return (p.duration - t_end.duration) / t_span; };
  const auto y = [&](const ParetoPoint& p) { return (p.energy - e_end.energy) / e_span; };

  // The epsilon chain with its ends, in increasing T.
  std::vector<ParetoPoint> chain = {t_end};
  for (const ParetoPoint& p : front.epsilon) {
    if (optimal(p)) chain.push_back(p);
  }
  chain.push_back(e_end);
  std::vector<ParetoPoint> all = chain;
  for (const ParetoPoint& p : front.gamma) {
    if (optimal(p)) all.push_back(p);
  }
  std::sort(all.begin(), all.end(), [](const ParetoPoint& a, const ParetoPoint& b) { return a.duration < b.duration; });
  std::sort(chain.begin(), chain.end(), [](const ParetoPoint& a, const ParetoPoint& b) { return a.duration < b.duration; });

  front.max_energy_rise = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < all.size(); ++k) {
    front.max_energy_rise = std::max(front.max_energy_rise, (all[k].energy - all[k - 1].energy) / e_span);
  }
  // Slopes along the chain in normalized coordinates; a convex front's rise.
  front.max_slope_drop = -std::numeric_limits<double>::infinity();
  double previous_slope = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const double dx = x(chain[k]) - x(chain[k - 1]);
    if (dx <= 1e-9) continue;
    const double slope = (y(chain[k]) - y(chain[k - 1])) / dx;
    if (std::isfinite(previous_slope)) front.max_slope_drop = std::max(front.max_slope_drop, previous_slope - slope);
    previous_slope = slope;
  }
  if (!std::isfinite(front.max_slope_drop)) front.max_slope_drop = 0.0;
  front.max_gamma_above_chain = -std::numeric_limits<double>::infinity();
  for (const ParetoPoint& p : front.gamma) {
    if (!optimal(p)) continue;
    const auto upper = std::upper_bound(chain.begin(), chain.end(), p.duration,
                                        [](double t, const ParetoPoint& q) { return t < q.duration; });
    if (upper == chain.begin() || upper == chain.end()) continue;  // at or beyond an end
    const ParetoPoint& right = *upper;
    const ParetoPoint& left = *(upper - 1);
    const double w = (p.duration - left.duration) / std::max(1e-15, right.duration - left.duration);
    const double chord = left.energy + w * (right.energy - left.energy);
    front.max_gamma_above_chain = std::max(front.max_gamma_above_chain, (p.energy - chord) / e_span);
  }
  if (!std::isfinite(front.max_gamma_above_chain)) front.max_gamma_above_chain = 0.0;
  front.knee_distance = -std::numeric_limits<double>::infinity();
  for (const ParetoPoint& p : all) {
    const double distance = (1.0 - x(p) - y(p)) / std::sqrt(2.0);
    if (distance > front.knee_distance) {
      front.knee_distance = distance;
      front.knee = p;
      front.knee_x = x(p);
      front.knee_y = y(p);
    }
  }
}

std::vector<ParetoFront> runParetoStudy(const ParetoStudySpec& spec,
                                        const std::vector<std::pair<std::string, ParameterValue>>& overrides,
                                        std::vector<StudyRecord>& records) {
  if (std::string error; !spec.IsValid(&error)) throw InputError(spec.source + ": pareto: " + error);
  std::vector<ParetoFront> fronts;
  for (const std::string& file : spec.scenarios) {
    const std::string name = std::filesystem::path(file).stem().string();
    for (const std::string& limits : spec.torque_limits) {
      for (const Discretization discretization : spec.discretizations) {
        auto settings = overrides;
        settings.emplace_back("torque_limits", ParameterValue(limits));
        settings.emplace_back("discretization", ParameterValue(std::string(toString(discretization))));
        fronts.push_back(computeParetoFront(loadScenarioWithOverrides(file, settings), name, spec, records));
      }
    }
  }
  return fronts;
}

}  // namespace catchopt::experiments
