#include "catchopt/experiments/document_path.hpp"

#include "catchopt/experiments/ball_section.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/scenario.hpp"

namespace catchopt::experiments {

std::unique_ptr<GeometricPath> documentPath(const ConfigDocument& document) {
  document.require({"path"}, "path");
  const RobotDescription robot = robotFromConfig(document);
  const Model model = robot.loadModel();
  const YamlReader node = document.section("path");
  PathConfig config = readPathConfig(node, document.baseDir());
  if (config.needsCatch() && !config.q_catch) {
    const auto ball = document.optionalSection("ball");
    if (!ball) node.fail("q_catch", "missing required list of numbers (or give a ball section)");
    config.q_catch = readBallSection(*ball, robot, *config.q_init).plan.q_catch;
  }
  return makePath(config, model);
}

}  // namespace catchopt::experiments
