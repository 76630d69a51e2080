#pragma once
// A shipped scenario under the report's problem: the experiment file with
// experiments::reportProblemOverrides() set (torque limits at interval
// midpoints only, no joint speed limits, Coulomb friction only, no rotor
// inertia). Tests of that problem (the midpoint scheme's excess, the
// optima the report's formulation gives) load the shipped files this way,
// so that the files themselves keep the physically faithful defaults.

#include <string>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/scenario_overrides.hpp"

namespace catchopt::testing {

inline experiments::Scenario loadReportProblemScenario(const std::string& path) {
  return experiments::scenarioFromConfig(
      experiments::loadConfigWithOverrides(path, experiments::reportProblemOverrides()));
}

}  // namespace catchopt::testing
