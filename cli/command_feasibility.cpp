// catchopt feasibility --config FILE [--N n] [--b-init b] [--json]: the exact
// verdict of the reachability analysis (docs/reachability.md) for a
// scenario's grid and b_init -- feasible or not, the interval of feasible
// b_init, and where infeasible the first empty stage and the limiting joint
// -- with the least time T_min against the scenario's T_catch. With viscous
// friction in the problem the verdict comes from re-linearized analyses
// (experiments/feasibility_run.hpp): "feasible" is proven, an infeasible
// verdict and the interval's ends are conservative.
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "catchopt/core/error.hpp"
#include "catchopt/experiments/feasibility_run.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct FeasibilityArguments {
  std::string config;
  std::optional<int> N;
  std::optional<double> b_init;
  std::vector<std::string> settings;  ///< --set KEY=VALUE
  bool json = false;
};

std::string intervalText(const nlohmann::json& interval) {
  if (interval.is_null()) return "empty";
  const nlohmann::json& upper = interval[1];
  return "[" + std::to_string(interval[0].get<double>()) + ", " +
         (upper.is_null() ? std::string("inf") : std::to_string(upper.get<double>())) + "]";
}

void printFeasibility(const nlohmann::json& out) {
  const nlohmann::json& feasible = out["feasible"];
  std::cout << "feasible:          " << (feasible.is_null() ? "open" : (feasible.get<bool>() ? "yes" : "no")) << "\n"
            << "b_init:            " << out["b_init"].get<double>() << " [1/s^2] (N = " << out["N"].get<int>()
            << ", s_begin = " << out["s_begin"].get<double>() << ")\n"
            << "b_init interval:   " << intervalText(out["b_init_interval"]) << "\n";
  if (!out["first_empty_stage"].is_null()) {
    std::cout << "first empty stage: " << out["first_empty_stage"].get<int>() << "\n"
              << "limiting joint:    " << (out["limiting_joint"].is_null() ? "none" : out["limiting_joint"].get<std::string>())
              << "\n";
  }
  std::cout << out["message"].get<std::string>() << "\n"
            << "time: coefficients " << out["timing_ms"]["coefficients"].get<double>() << " ms, analysis "
            << out["timing_ms"]["analysis"].get<double>() << " ms\n";
}

void run(const FeasibilityArguments& args) {
  experiments::Scenario scenario = experiments::scenarioFromConfig(
      experiments::loadConfigWithOverrides(args.config, experiments::parseKeySettings(args.settings)));
  PathParameterSettings& settings = scenario.settings;
  if (args.N) settings.num_points = *args.N;
  requireFinite(args.b_init, "--b-init");
  if (args.b_init) settings.b_init = *args.b_init;
  nlohmann::json out = experiments::scenarioFeasibility(scenario);
  out["config"] = args.config;
  if (args.json) {
    std::cout << out.dump() << "\n";
  } else {
    printFeasibility(out);
  }
}

void setup(CLI::App& app) {
  auto [command, args] = addCommand(
      app, "feasibility", "exact feasibility of a scenario's grid and b_init by reachability analysis", &run);
  command->add_option("--config", args->config, "scenario YAML file (e.g. experiments/reference.yaml)")->required();
  addSetOption(command, args->settings);
  command->add_option("--N", args->N, "number of grid points, >= 2 (overrides the scenario)");
  command->add_option("--b-init", args->b_init, "b_0 = s'(s_begin)^2 [1/s^2], >= 0 (overrides the scenario)");
  addJsonFlag(command, args->json, "print one JSON object");
}

const CommandRegistrar registrar(21, setup);

}  // namespace
}  // namespace catchopt::cli
