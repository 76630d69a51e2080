// The report's path-smoothing heuristic ("Path Generation"): the same
// motion smoothed once with a large gravity weight w_g and once with large
// difference weights w_d, w_a (experiments/report/path_smoothing.yaml).
// Report: "for a large w_d and w_a, only the 2nd joint tries to stay
// vertical", "for a large w_g, only wrist joints are still smooth".
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/urdf.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "catchopt/problems/path_smoothing.hpp"
#include "catchopt/solvers/solver.hpp"
#include "findings.hpp"

namespace catchopt::reproduce {

namespace {
const char* const kSettings[] = {"large_gravity", "large_smoothness"};
// A departure from the straight line that shows in the report's kind of plot [rad].
constexpr double kVisibleBend = 0.01;

// The weighting named setting: its cell of the file's sweep (kSettings order).
experiments::PathConfig smoothingSection(const fs::path& config_path, const std::string& setting,
                                          RobotDescription& robot) {
  const experiments::SweepSpec spec = experiments::loadSweepSpec(config_path.string());
  const std::vector<experiments::Cell> cells = spec.cells();
  const auto index = static_cast<std::size_t>(std::find(std::begin(kSettings), std::end(kSettings), setting) - std::begin(kSettings));
  if (cells.size() != std::size(kSettings) || index >= cells.size()) {
    throw InputError(config_path.string() + ": sweep: expected one cell per weighting (large_gravity, large_smoothness)");
  }
  const std::string text = experiments::overrideScenarioText(spec.source_text, cells[index].values);
  const experiments::ConfigDocument document =
      experiments::parseConfig(text, config_path.string(), config_path.parent_path().string());
  robot = experiments::robotFromConfig(document);
  const experiments::YamlReader node = document.section("path");
  experiments::PathConfig section = experiments::readPathConfig(node, document.baseDir());
  if (section.kind != "smooth") node.fail("kind", "expected smooth, got '" + section.kind + "'");
  if (!section.q_catch) node.fail("q_catch", "missing required list of numbers");
  return section;
}

// Runs in a worker: solves one weighting, writes its points, returns its figures.
std::string smoothOne(const fs::path& config_path, const std::string& setting, const fs::path& folder) {
  RobotDescription robot;
  const experiments::PathConfig section = smoothingSection(config_path, setting, robot);
  const Model model = robot.loadModel();
  const Eigen::VectorXd& q_init = *section.q_init;
  const Eigen::VectorXd& q_catch = *section.q_catch;
  if (q_init.size() != model.nq) throw InputError(config_path.string() + ": path.q_init: expected one value per joint");
  const PathSmoothingSettings& settings = section.smoothing;
  const PathSmoothingProblem problem(model, q_init, q_catch, settings);
  const auto solver = makeSolver(section.smoothing_solver);
  const SolveResult result = solver->solve(problem);
  nlohmann::json out;
  out["status"] = std::string(toString(result.status));
  out["solver"] = solver->name();
  out["solve_ms"] = result.solve_ms;
  out["message"] = result.message;
  if (!result.hasSolution()) return out.dump();

  const Eigen::MatrixXd points = problem.points(result.x);
  const int n = static_cast<int>(points.rows());
  CheckedOutputFile csv_file((folder / (setting + ".csv")).string());
  std::ostream& csv = csv_file.stream();
  csv << "s";
  for (int j = 1; j <= model.nq; ++j) csv << ",q" << j;
  for (int j = 1; j <= model.nq; ++j) csv << ",line" << j;
  csv << "\n" << std::setprecision(10);
  std::vector<double> deviation(static_cast<std::size_t>(model.nq), 0.0), bending(static_cast<std::size_t>(model.nq), 0.0);
  const double h = 1.0 / (n - 1);
  for (int k = 0; k < n; ++k) {
    const double s = k * h;
    const Eigen::VectorXd line = q_init + s * (q_catch - q_init);
    csv << s;
    for (int j = 0; j < model.nq; ++j) csv << "," << points(k, j);
    for (int j = 0; j < model.nq; ++j) csv << "," << line(j);
    csv << "\n";
    for (int j = 0; j < model.nq; ++j) {
      auto& d = deviation[static_cast<std::size_t>(j)];
      d = std::max(d, std::abs(points(k, j) - line(j)));
      // int q_j''^2 ds, the smoothness the report's K_a measures.
      if (k > 0 && k < n - 1) {
        const double second = (points(k + 1, j) - 2.0 * points(k, j) + points(k - 1, j)) / (h * h);
        bending[static_cast<std::size_t>(j)] += h * second * second;
      }
    }
  }
  csv_file.commit();
  const PathSmoothingCost cost = problem.cost(result.x);
  out["deviation"] = deviation;
  out["bending"] = bending;
  out["cost_gravity"] = cost.gravity;
  out["cost_velocity"] = cost.velocity;
  out["cost_acceleration"] = cost.acceleration;
  out["weight_gravity"] = settings.weight_gravity;
  out["weight_velocity"] = settings.weight_velocity;
  out["weight_acceleration"] = settings.weight_acceleration;
  return out.dump();
}

std::vector<double> listOf(const nlohmann::json& result, const std::string& key) {
  if (!result.contains(key) || !result[key].is_array()) throw std::runtime_error("path smoothing returned no " + key);
  return result[key].get<std::vector<double>>();
}
}  // namespace

std::vector<Finding> pathSmoothing(const Context& context) {
  Finding f = startFinding("path_smoothing", "The path-smoothing heuristic for large w_g and for large w_d, w_a",
                           "\"For a large w_d and w_a, only the 2nd joint tries to stay vertical because it is mostly "
                           "influenced by the gravity\"; \"for a large w_g, only wrist joints are still smooth\"");
  const fs::path folder = context.freshFolder(f.id);
  const fs::path config = context.experiment("report/path_smoothing.yaml");
  const SweepRun run = runJobs(context, "path smoothing of catchopt reproduce", {kSettings[0], kSettings[1]}, config, folder,
                               [&](const std::string& setting) { return smoothOne(config, setting, folder); });
  std::map<std::string, nlohmann::json> results;
  for (const SweepCell& cell : run.cells) {
    if (cell.status != "optimal") {
      throw std::runtime_error("path smoothing " + cell.parameters.value("job", "") + " ended " + cell.status + ": " +
                               cell.result.value("message", ""));
    }
    results[cell.parameters.value("job", "")] = cell.result;
  }
  const std::vector<double> gravity_dev = listOf(results.at("large_gravity"), "deviation");
  const std::vector<double> smooth_dev = listOf(results.at("large_smoothness"), "deviation");
  // Large w_d, w_a: joint 2 (index 1) the one that departs from the straight line.
  double other_max = 0.0;
  for (std::size_t j = 0; j < smooth_dev.size(); ++j) {
    if (j != 1) other_max = std::max(other_max, smooth_dev[j]);
  }
  const bool joint2_alone = smooth_dev[1] >= kVisibleBend && smooth_dev[1] > 2.0 * other_max;
  // Large w_g: the wrist joints (4, 5, 6) bend less than the arm joints 2 and 3.
  const double wrist_max = std::max({gravity_dev[3], gravity_dev[4], gravity_dev[5]});
  const bool wrist_smooth = wrist_max < std::min(gravity_dev[1], gravity_dev[2]);
  f.verdict = joint2_alone && wrist_smooth ? Verdict::kAgree : joint2_alone || wrist_smooth ? Verdict::kPartly : Verdict::kDiffer;
  auto list = [](const std::vector<double>& v) {
    std::string text;
    for (std::size_t j = 0; j < v.size(); ++j) text += (j ? ", " : "") + fixed(v[j], 3);
    return text;
  };
  f.ours = "largest departure from the straight joint line per joint [rad]: large w_d, w_a (" + list(smooth_dev) +
           "); large w_g (" + list(gravity_dev) + ")";
  f.rule = "claim 1 holds if, with large w_d and w_a, joint 2 departs from the straight line by at least 0.01 rad "
           "and more than twice as far as any other joint; claim 2 if, with large w_g, each wrist joint (4, 5, 6) departs less than joints 2 "
           "and 3; agree if both hold, partly if one, differ if neither";
  f.explanation = std::string("Claim 1 ") + (joint2_alone ? "holds" : "does not hold") + ", claim 2 " +
                  (wrist_smooth ? "holds" : "does not hold") +
                  ". The gravity torque depends on joints 2, 3 and 5 only (joint 1 turns about the vertical), so a "
                  "large w_g bends those towards the configurations of small holding torque, and the wrist joints that "
                  "gravity barely loads stay on their straight line. With the difference terms dominant the path is "
                  "nearly straight and what gravity still moves is mostly joint 2, the joint with the largest holding "
                  "torque. The report's paths (its figure) are not given as numbers; the comparison is of this shape only.";
  std::string table = "| weighting | w_g | w_d | w_a | solver | solve [ms] | gravity term | velocity term | "
                      "acceleration term |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const char* setting : kSettings) {
    const auto& r = results.at(setting);
    table += std::string("| ") + setting + " | " + number(numberOr(r, "weight_gravity")) + " | " +
             number(numberOr(r, "weight_velocity")) + " | " + number(numberOr(r, "weight_acceleration")) + " | " +
             r.value("solver", "") + " | " + fixed(numberOr(r, "solve_ms"), 1) + " | " + number(numberOr(r, "cost_gravity")) +
             " | " + number(numberOr(r, "cost_velocity")) + " | " + number(numberOr(r, "cost_acceleration")) + " |\n";
  }
  f.details.push_back(table);
  const std::string script =
      plotHeader("path_smoothing", 1000, 800) + "set datafile separator ','\n"
      "set key autotitle columnhead outside right\nset grid\nset multiplot layout 2,1\nset xlabel 's'; set ylabel 'q [rad]'\n"
      "set title 'Large w_d, w_a: smoothed path (solid) and straight joint line (dashed)'\n"
      "plot for [j=1:6] 'large_smoothness.csv' using 's':sprintf('q%d', j) with lines lw 2 lc j title sprintf('q%d', j), \\\n"
      "     for [j=1:6] 'large_smoothness.csv' using 's':sprintf('line%d', j) with lines dt 2 lc j notitle\n"
      "set title 'Large w_g: smoothed path (solid) and straight joint line (dashed)'\n"
      "plot for [j=1:6] 'large_gravity.csv' using 's':sprintf('q%d', j) with lines lw 2 lc j title sprintf('q%d', j), \\\n"
      "     for [j=1:6] 'large_gravity.csv' using 's':sprintf('line%d', j) with lines dt 2 lc j notitle\nunset multiplot\n";
  f.outputs.push_back(drawPlot(context, folder, "path_smoothing", script, folder / "large_gravity.csv"));
  f.outputs.push_back(context.link("large_gravity.csv", folder / "large_gravity.csv"));
  f.outputs.push_back(context.link("large_smoothness.csv", folder / "large_smoothness.csv"));
  f.experiments = {context.link("experiments/report/path_smoothing.yaml", config)};
  return {f};
}

}  // namespace catchopt::reproduce
