// The `path:` section: strict reading per kind, CSV tables, and the path.
#include "catchopt/experiments/path_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "catchopt/core/error.hpp"
#include "catchopt/core/resource_caps.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path/path_joint_limits.hpp"
#include "catchopt/core/path/quartic_path.hpp"
#include "catchopt/core/path/sampled_path.hpp"
#include "catchopt/core/path/spline_path.hpp"
#include "catchopt/core/path/waypoint_path.hpp"
#include "catchopt/solvers/solver.hpp"

namespace catchopt::experiments {

namespace {

const std::vector<std::string> kKinds = {"cubic", "quartic", "smooth", "waypoints", "samples"};

// The keys each kind takes (rows of pathConfigKeys()).
std::vector<std::string> keysOf(const std::string& kind) {
  if (kind == "cubic") return {"kind", "q_init", "q_catch", "tangent_factors", "dq_start", "dq_end"};
  if (kind == "quartic") {
    return {"kind", "q_init", "q_catch", "tangent_factors", "dq_start", "dq_end", "s_now", "q_catch_previous",
            "num_samples"};
  }
  if (kind == "smooth") {
    return {"kind", "q_init", "q_catch", "num_points", "weight_gravity", "weight_velocity", "weight_acceleration",
            "solver", "waypoint_count"};
  }
  if (kind == "waypoints") return {"kind", "waypoints", "file", "s", "dq_start", "dq_end"};
  return {"kind", "file"};
}

Eigen::VectorXd vectorOf(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::optional<Eigen::VectorXd> optionalVector(const YamlReader& path, const std::string& key, Eigen::Index size) {
  const auto values = path.optionalDoubles(key);
  if (!values) return std::nullopt;
  if (size >= 0 && static_cast<Eigen::Index>(values->size()) != size) {
    path.fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(values->size()));
  }
  if (values->empty()) path.fail(key, "expected at least one number");
  return vectorOf(*values);
}

// A field of a CSV line or a YAML scalar: the whole text a number
// (nan and inf included, so that they are refused rather than taken for text).
bool isNumber(std::string field, double& value) {
  const auto first = field.find_first_not_of(" \t\r");
  const auto last = field.find_last_not_of(" \t\r");
  if (first == std::string::npos) return false;
  field = field.substr(first, last - first + 1);
  char* end = nullptr;
  value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size();
}

bool parseNumber(const std::string& field, double& value) { return isNumber(field, value) && std::isfinite(value); }

// Rows of numbers of a CSV file, each of columns values (the first row's
// count when columns < 0). '#' lines and blank lines are skipped; a first
// line without any number is a header (its field count must match).
Eigen::MatrixXd readCsv(const YamlReader& path, const std::string& file, Eigen::Index columns) {
  std::ifstream in(file);
  if (!in) path.fail("file", file + ": cannot read the file");
  std::vector<std::vector<double>> rows;
  std::string line;
  bool first_line = true;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    std::vector<double> values(fields.size());
    bool numeric = true, any_number = false;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      numeric = parseNumber(fields[i], values[i]) && numeric;
      any_number = isNumber(fields[i], values[i]) || any_number;
    }
    const std::string where = file + ":" + std::to_string(number) + ": ";
    if (columns < 0) columns = static_cast<Eigen::Index>(fields.size());
    if (static_cast<Eigen::Index>(fields.size()) != columns) {
      path.fail("file", where + "expected " + std::to_string(columns) + " columns, got " + std::to_string(fields.size()));
    }
    if (first_line && !any_number) {
      first_line = false;
      continue;  // the header: no field is a number
    }
    first_line = false;
    if (!numeric) path.fail("file", where + "expected " + std::to_string(columns) + " finite numbers, got " + quotedText(line));
    rows.push_back(values);
  }
  Eigen::MatrixXd table(static_cast<Eigen::Index>(rows.size()), std::max<Eigen::Index>(columns, 0));
  for (std::size_t r = 0; r < rows.size(); ++r) table.row(static_cast<Eigen::Index>(r)) = vectorOf(rows[r]).transpose();
  return table;
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path given(file);
  if (given.is_absolute() || base_dir.empty()) return given.lexically_normal().string();
  return (std::filesystem::path(base_dir) / given).lexically_normal().string();
}

Eigen::MatrixXd inlineWaypoints(const YamlReader& path) {
  const std::vector<YamlReader> rows = path.at("waypoints").elements();
  Eigen::MatrixXd points;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<YamlReader> values = rows[r].elements();
    if (r == 0) points.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(values.size()));
    if (static_cast<Eigen::Index>(values.size()) != points.cols() || values.empty()) {
      rows[r].fail("", "expected " + std::to_string(points.cols()) + " numbers (as the first waypoint), got " +
                           std::to_string(values.size()));
    }
    for (std::size_t c = 0; c < values.size(); ++c) {
      double value = 0.0;
      if (!parseNumber(values[c].asString(), value)) values[c].fail("", "expected a finite number");
      points(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = value;
    }
  }
  return points;
}

// Builds the core path so that its own checks (zero chord, knot order)
// surface with the key path.
template <typename Make>
void checkWith(const YamlReader& path, const std::string& key, Make make) {
  try {
    make();
  } catch (const InputError& error) {
    path.fail(key, error.what());
  }
}

void readWaypoints(const YamlReader& path, const std::string& base_dir, PathConfig& config) {
  if (path.has("waypoints") == path.has("file")) path.fail("", "give either waypoints (a list) or file (a CSV), not both");
  config.data_key = path.path() + (path.has("file") ? ".file" : ".waypoints");
  config.points = path.has("file") ? readCsv(path, resolve(path.getString("file"), base_dir), -1) : inlineWaypoints(path);
  const std::string data = path.has("file") ? "file" : "waypoints";
  if (config.points.rows() < 2) path.fail(data, "need at least 2 waypoints, got " + std::to_string(config.points.rows()));
  const Eigen::Index n = config.points.cols();
  if (auto s = optionalVector(path, "s", config.points.rows())) config.knots = *s;
  config.dq_start = optionalVector(path, "dq_start", n);
  config.dq_end = optionalVector(path, "dq_end", n);
  checkWith(path, path.has("s") ? "s" : data,
            [&] { WaypointPath(config.points, config.knots, config.dq_start, config.dq_end); });
}

void readSamples(const YamlReader& path, const std::string& base_dir, PathConfig& config) {
  config.data_key = path.path() + ".file";
  const Eigen::MatrixXd table = readCsv(path, resolve(path.getString("file"), base_dir), -1);
  if (table.cols() < 2) path.fail("file", "expected columns s, q1, ..., qn (at least 2), got " + std::to_string(table.cols()));
  config.knots = table.col(0);
  config.points = table.rightCols(table.cols() - 1);
  checkWith(path, "file", [&] { SampledPath(config.knots, config.points); });
}

void readEnds(const YamlReader& path, PathConfig& config) {
  config.q_init = optionalVector(path, "q_init", -1);
  if (!config.q_init) path.fail("q_init", "missing required list of numbers");
  const Eigen::Index n = config.q_init->size();
  config.q_catch = optionalVector(path, "q_catch", n);
  if (config.kind == "smooth") {
    PathSmoothingSettings& s = config.smoothing;
    s.num_points = path.optionalInt("num_points").value_or(s.num_points);
    s.weight_gravity = path.optionalDouble("weight_gravity").value_or(s.weight_gravity);
    s.weight_velocity = path.optionalDouble("weight_velocity").value_or(s.weight_velocity);
    s.weight_acceleration = path.optionalDouble("weight_acceleration").value_or(s.weight_acceleration);
    if (std::string error; !s.IsValid(&error)) path.fail("", error);
    config.smoothing_solver = path.optionalString("solver").value_or(config.smoothing_solver);
    if (auto count = path.optionalInt("waypoint_count")) {
      if (*count < 2 || *count > s.num_points) {
        path.fail("waypoint_count", "must be in [2, num_points = " + std::to_string(s.num_points) + "], got " +
                                        std::to_string(*count));
      }
      config.waypoint_count = *count;
    }
    return;
  }
  const bool explicit_tangents = path.has("dq_start") || path.has("dq_end");
  if (explicit_tangents && path.has("tangent_factors")) {
    path.fail("tangent_factors", "give either tangent_factors or dq_start/dq_end, not both");
  }
  if (explicit_tangents) {
    if (!path.has("dq_start") || !path.has("dq_end")) path.fail(path.has("dq_start") ? "dq_end" : "dq_start", "give dq_start and dq_end together");
    config.dq_start = optionalVector(path, "dq_start", n);
    config.dq_end = optionalVector(path, "dq_end", n);
  } else if (auto factors = optionalVector(path, "tangent_factors", 2)) {
    config.tangent_factors = *factors;
  }
  if (config.kind == "quartic") {
    config.s_now = path.optionalDouble("s_now").value_or(0.0);
    if (!(config.s_now >= 0.0 && config.s_now < 1.0)) path.fail("s_now", "must be in [0, 1)");
    config.q_catch_previous = optionalVector(path, "q_catch_previous", n);
    config.num_samples = path.optionalInt("num_samples").value_or(config.num_samples);
    if (config.num_samples < 3) path.fail("num_samples", "must be >= 3");
    if (config.num_samples > caps::kMaxSmoothingPoints) {
      path.fail("num_samples", "must be <= " + std::to_string(caps::kMaxSmoothingPoints) + " (the cap on fit points)");
    }
  }
}

}  // namespace

bool PathConfig::needsCatch() const { return kind == "cubic" || kind == "quartic" || kind == "smooth"; }

Eigen::VectorXd PathConfig::start() const {
  if (!needsCatch()) return points.row(0).transpose();
  if (!q_init) throw InputError(source + ": " + key_path + ".q_init: missing");
  return *q_init;
}

Eigen::VectorXd PathConfig::end() const {
  if (!needsCatch()) return points.row(points.rows() - 1).transpose();
  if (!q_catch) throw InputError(source + ": " + key_path + ".q_catch: missing (give it, or a ball section)");
  return *q_catch;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> PathConfig::cubicTangents() const {
  if (dq_start && dq_end) return {*dq_start, *dq_end};
  const Eigen::VectorXd delta = end() - start();
  return {tangent_factors[0] * delta, tangent_factors[1] * delta};
}

PathConfig readPathConfig(const YamlReader& path, const std::string& base_dir) {
  PathConfig config;
  config.source = path.source();
  config.key_path = path.path();
  if (path.has("type")) path.fail("type", "renamed to 'kind' (cubic, quartic, smooth, waypoints or samples)");
  config.kind = path.optionalString("kind").value_or("cubic");
  if (std::find(kKinds.begin(), kKinds.end(), config.kind) == kKinds.end()) {
    path.fail("kind", "expected cubic, quartic, smooth, waypoints or samples, got " + quotedText(config.kind));
  }
  path.rejectUnknownKeys(keysOf(config.kind));
  if (config.kind == "waypoints") {
    readWaypoints(path, base_dir, config);
  } else if (config.kind == "samples") {
    readSamples(path, base_dir, config);
  } else {
    readEnds(path, config);
  }
  return config;
}

}  // namespace catchopt::experiments

namespace catchopt::experiments {

namespace {

void checkSize(const PathConfig& config, const std::string& key, Eigen::Index size, const Model& model) {
  if (size != model.nq) {
    throw InputError(config.source + ": " + key + ": " + std::to_string(size) + " joints, the robot '" + model.name +
                     "' has " + std::to_string(model.nq));
  }
}

std::unique_ptr<GeometricPath> smoothPath(const PathConfig& config, const Model& model) {
  const PathSmoothingProblem problem(model, config.start(), config.end(), config.smoothing);
  const auto solver = makeSolver(config.smoothing_solver);
  const SolveResult result = solver->solve(problem);
  if (!result.hasSolution()) {
    // No path to go on with: the file asked for a smoothing its backend could not deliver.
    throw InputError(config.source + ": " + config.key_path + ": path smoothing (" + solver->name() +
                             ") returned no solution: " + std::string(toString(result.status)) +
                             (result.message.empty() ? "" : " (" + result.message + ")"));
  }
  if (config.waypoint_count == 0) return std::make_unique<SplinePath>(problem.toPath(result.x));
  // Waypoints through the optimum: K of its N points, evenly spaced by index
  // (both ends kept), as a waypoints path with its default chord-length knots.
  const Eigen::MatrixXd points = problem.points(result.x);
  const int k_count = config.waypoint_count;
  Eigen::MatrixXd waypoints(k_count, points.cols());
  for (int k = 0; k < k_count; ++k) {
    const long index = std::lround(static_cast<double>(k) * static_cast<double>(points.rows() - 1) / (k_count - 1));
    waypoints.row(k) = points.row(index);
  }
  return std::make_unique<WaypointPath>(waypoints);
}

std::unique_ptr<GeometricPath> buildPath(const PathConfig& config, const Model& model) {
  const std::string& key = config.key_path;
  if (config.kind == "waypoints") {
    checkSize(config, config.data_key, config.points.cols(), model);
    return std::make_unique<WaypointPath>(config.points, config.knots, config.dq_start, config.dq_end);
  }
  if (config.kind == "samples") {
    checkSize(config, config.data_key, config.points.cols(), model);
    return std::make_unique<SampledPath>(config.knots, config.points);
  }
  const Eigen::VectorXd q_init = config.start(), q_catch = config.end();
  checkSize(config, key + ".q_init", q_init.size(), model);
  checkSize(config, key + ".q_catch", q_catch.size(), model);
  if (config.kind == "smooth") return smoothPath(config, model);
  if (config.kind == "cubic") {
    const auto [dq_start, dq_end] = config.cubicTangents();
    return std::make_unique<CubicPath>(q_init, q_catch, dq_start, dq_end);
  }
  // quartic: the first cubic, then its regeneration towards q_catch.
  PathConfig first = config;
  first.q_catch = config.q_catch_previous.value_or(q_catch);
  const auto [dq_start, dq_end] = first.cubicTangents();
  const CubicPath cubic(q_init, *first.q_catch, dq_start, dq_end);
  return std::make_unique<QuarticPath>(QuarticPath::regenerate(cubic, config.s_now, q_catch, config.num_samples));
}

}  // namespace

std::unique_ptr<GeometricPath> makePath(const PathConfig& config, const Model& model) {
  std::unique_ptr<GeometricPath> path = buildPath(config, model);
  if (const auto excursion = checkPathJointLimits(*path, model)) {
    throw InputError(config.source + ": " + config.data_key + ": " + describeExcursion(*excursion));
  }
  return path;
}

const std::vector<ConfigKey>& pathConfigKeys() {
  static const std::vector<ConfigKey> keys = {
      {"path", "map", "required", "", "the joint path q(s), s in [0, 1] (docs/paths.md)"},
      {"path.kind", "string", "cubic", "", "cubic | quartic | smooth | waypoints | samples (docs/paths.md)"},
      {"path.q_init", "list of numbers", "required", "rad", "cubic, quartic, smooth: q(0)"},
      {"path.q_catch", "list of numbers", "required", "rad",
       "cubic, quartic, smooth: q(1); left out when a ball section gives the catch point"},
      {"path.tangent_factors", "list of 2 numbers", "[0.5, 1.5]", "",
       "cubic, quartic: q'(0) = f0 (q_catch - q_init), q'(1) = f1 (q_catch - q_init)"},
      {"path.dq_start", "list of numbers", "from tangent_factors / natural", "rad",
       "cubic, quartic: q'(0) = dq/ds at s = 0 (with dq_end); waypoints: start tangent (else natural end)"},
      {"path.dq_end", "list of numbers", "from tangent_factors / natural", "rad",
       "cubic, quartic: q'(1) = dq/ds at s = 1 (with dq_start); waypoints: end tangent (else natural end)"},
      {"path.s_now", "number", "0", "", "quartic: where the quartic leaves the cubic, in [0, 1)"},
      {"path.q_catch_previous", "list of numbers", "q_catch", "rad", "quartic: the cubic's end, before the catch point moved"},
      {"path.num_samples", "integer", "50", "", "quartic: grid points of the least-squares fit to the cubic (>= 3)"},
      {"path.num_points", "integer", "50", "", "smooth: path points N, ends included (>= 3)"},
      {"path.weight_gravity", "number", "0.01", "1/(N m)^2", "smooth: weight of the gravity torques"},
      {"path.weight_velocity", "number", "1", "1/rad^2", "smooth: weight of the first differences"},
      {"path.weight_acceleration", "number", "0.001", "1/rad^2", "smooth: weight of the second differences"},
      {"path.solver", "string", "ceres", "", "smooth: backend of the smoothing problem (catchopt solvers)"},
      {"path.waypoint_count", "integer", "none (the spline through every point)", "",
       "smooth: a waypoints path (chord-length knots) through this many of the optimum's points, evenly spaced by index, ends kept (2 .. num_points)"},
      {"path.waypoints", "list of lists of numbers", "required (or file)", "rad", "waypoints: the configurations, one list each"},
      {"path.file", "string", "required", "",
       "waypoints: CSV, one row per waypoint, columns q1..qn; samples: CSV, columns s, q1..qn (relative to this file)"},
      {"path.s", "list of numbers", "chord length", "", "waypoints: knots, strictly increasing from 0 to 1"},
  };
  return keys;
}

}  // namespace catchopt::experiments
