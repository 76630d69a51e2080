#pragma once
// The ball section of a scenario: from a throw (given, or drawn at random
// with a seed) to q_catch by the catch-point heuristic and inverse
// kinematics. Private to scenario.cpp.
#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/yaml_reader.hpp"

namespace catchopt::experiments {

/// Reads `ball:` and fills scenario.ball and scenario.q_catch (the IK
/// solution nearest q_init). scenario.robot_path and q_init must be set.
/// Throws InputError when the throw is not catchable, naming the reason.
void readBall(const YamlReader& ball, Scenario& scenario);

}  // namespace catchopt::experiments
