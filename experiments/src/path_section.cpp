// STAND-IN reader of `path:` (path_section.hpp), today's cubic path.
#include "catchopt/experiments/path_section.hpp"

namespace catchopt::experiments {

namespace {

Eigen::VectorXd numbers(const YamlReader& node, const std::string& key, int size) {
  const std::vector<double> values = node.getDoubles(key);
  if (size >= 0 && static_cast<int>(values.size()) != size) {
    node.fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

QuarticSection readQuartic(const YamlReader& node, int nq) {
  node.rejectUnknownKeys(keyNames(pathSectionKeys(), "path.quartic"));
  QuarticSection quartic;
  quartic.s_now = node.getDouble("s_now");
  quartic.q_catch_new = numbers(node, "q_catch_new", nq);
  quartic.num_samples = node.optionalInt("num_samples").value_or(quartic.num_samples);
  return quartic;
}

SmoothSection readSmooth(const YamlReader& node) {
  node.rejectUnknownKeys(keyNames(pathSectionKeys(), "path.smooth"));
  SmoothSection smooth;
  PathSmoothingSettings& s = smooth.settings;
  s.num_points = node.optionalInt("num_points").value_or(s.num_points);
  s.weight_gravity = node.optionalDouble("weight_gravity").value_or(s.weight_gravity);
  s.weight_velocity = node.optionalDouble("weight_velocity").value_or(s.weight_velocity);
  s.weight_acceleration = node.optionalDouble("weight_acceleration").value_or(s.weight_acceleration);
  smooth.solver = node.optionalString("solver").value_or(smooth.solver);
  if (std::string error; !s.IsValid(&error)) node.fail("", error);
  return smooth;
}

}  // namespace

std::pair<Eigen::VectorXd, Eigen::VectorXd> PathSection::tangents(const Eigen::VectorXd& q_catch_value) const {
  if (explicit_tangents) return {dq_start, dq_end};
  const Eigen::VectorXd delta = q_catch_value - q_init;
  return {tangent_factors[0] * delta, tangent_factors[1] * delta};
}

PathSection readPathSection(const YamlReader& path, const std::string& /*base_dir*/) {
  path.rejectUnknownKeys(keyNames(pathSectionKeys(), "path"));
  PathSection section;
  section.type = path.optionalString("type").value_or("cubic");
  if (section.type != "cubic") path.fail("type", "only 'cubic' is supported here, got '" + section.type + "'");
  section.q_init = numbers(path, "q_init", -1);
  const int nq = static_cast<int>(section.q_init.size());
  if (path.has("q_catch")) section.q_catch = numbers(path, "q_catch", nq);
  section.explicit_tangents = path.has("dq_start") || path.has("dq_end");
  section.tangent_factors_given = path.has("tangent_factors");
  if (section.explicit_tangents && section.tangent_factors_given) {
    path.fail("tangent_factors", "give either tangent_factors or dq_start/dq_end, not both");
  }
  if (section.explicit_tangents) {
    section.dq_start = numbers(path, "dq_start", nq);
    section.dq_end = numbers(path, "dq_end", nq);
  } else if (section.tangent_factors_given) {
    section.tangent_factors = numbers(path, "tangent_factors", 2);
  }
  if (auto quartic = path.optionalChild("quartic")) section.quartic = readQuartic(*quartic, nq);
  if (auto smooth = path.optionalChild("smooth")) section.smooth = readSmooth(*smooth);
  return section;
}

const std::vector<ConfigKey>& pathSectionKeys() {
  static const std::vector<ConfigKey> keys = {
      {"path", "map", "required", "", "the geometric path q(s), s in [0, 1]"},
      {"path.type", "string", "cubic", "", "the path kind: cubic (Hermite cubic through q_init and q_catch)"},
      {"path.q_init", "list of numbers", "required", "rad", "q(0), one entry per joint"},
      {"path.q_catch", "list of numbers", "required without ball", "rad", "q(1); with a ball section it comes from the catch point"},
      {"path.tangent_factors", "list of numbers", "[0.5, 1.5]", "", "q'(0) = f0 (q_catch - q_init), q'(1) = f1 (q_catch - q_init)"},
      {"path.dq_start", "list of numbers", "from tangent_factors", "rad", "q'(0), given with dq_end instead of tangent_factors"},
      {"path.dq_end", "list of numbers", "from tangent_factors", "rad", "q'(1), given with dq_start"},
      {"path.quartic", "map", "none", "", "`catchopt path --kind quartic`: the quartic regenerated from the cubic"},
      {"path.quartic.s_now", "number", "required", "", "path position the quartic starts from"},
      {"path.quartic.q_catch_new", "list of numbers", "required", "rad", "the new catch configuration"},
      {"path.quartic.num_samples", "integer", "50", "", "grid of the least-squares fit"},
      {"path.smooth", "map", "none", "", "`catchopt path --kind smooth`: the path-smoothing NLP, a natural C2 spline"},
      {"path.smooth.num_points", "integer", "50", "", "path points N, ends included, >= 3"},
      {"path.smooth.weight_gravity", "number", "0.01", "1/(N m)^2", "weight of the gravity torques"},
      {"path.smooth.weight_velocity", "number", "1", "", "weight of the path length (first differences)"},
      {"path.smooth.weight_acceleration", "number", "0.001", "", "weight of the curvature (second differences)"},
      {"path.smooth.solver", "string", "ceres", "", "backend of the smoothing NLP"},
  };
  return keys;
}

}  // namespace catchopt::experiments
