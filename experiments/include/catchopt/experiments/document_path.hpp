#pragma once
// The path of any configuration file with a path section (experiments/path.yaml,
// a scenario, experiments/examples/): what `catchopt path` samples and
// catchopt.path_from_config() returns. No problem section is needed.
#include <memory>

#include "catchopt/core/geometric_path.hpp"
#include "catchopt/experiments/config.hpp"

namespace catchopt::experiments {

/// The document's path for its robot (`robot:`, default irb120); for the
/// kinds that run to q_catch, a ball section instead of path.q_catch gives
/// it from the catch point. Throws InputError naming the file and key.
std::unique_ptr<GeometricPath> documentPath(const ConfigDocument& document);

}  // namespace catchopt::experiments
