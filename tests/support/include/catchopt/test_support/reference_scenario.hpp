#pragma once
// The reference scenario (experiments/reference.yaml) loaded once per
// benchmark program: the robot, its Data and the scenario's path, and the
// scenario's problem settings at a chosen N and objective.

#include <memory>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/problems/path_parameter_builder.hpp"

namespace catchopt::benchmarks {

struct ReferenceScenario {
  experiments::Scenario scenario = experiments::loadScenario(CATCHOPT_SOURCE_DIR "/experiments/reference.yaml");
  Model model = scenario.robot.loadModel();
  Data data{model};
  std::unique_ptr<GeometricPath> path = experiments::makeScenarioPath(scenario);

  PathParameterSettings settings(int N, PathObjective objective) const {
    PathParameterSettings s = scenario.settings;
    s.num_points = N;
    s.objective = objective;
    return s;
  }
  PathParameterData problemData(int N, PathObjective objective) {
    return buildPathParameterData(model, data, *path, settings(N, objective));
  }
};

/// The one instance of the program (loaded on first use).
inline ReferenceScenario& reference() {
  static ReferenceScenario instance;
  return instance;
}

}  // namespace catchopt::benchmarks
