#include "catchopt/experiments/cell_profiles.hpp"

#include <cmath>
#include <limits>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

namespace {

ProfileArray arrayOf(const std::string& name, const Eigen::MatrixXd& matrix) {
  ProfileArray array{name, static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), {}};
  array.values.assign(matrix.data(), matrix.data() + matrix.size());  // Eigen is column-major
  return array;
}

ProfileArray rowOf(const std::string& name, const Eigen::VectorXd& vector) {
  ProfileArray array{name, 1, static_cast<int>(vector.size()), {}};
  array.values.assign(vector.data(), vector.data() + vector.size());
  return array;
}

}  // namespace

std::vector<ProfileArray> cellProfiles(const ScenarioSolve& solve) {
  std::vector<ProfileArray> arrays;
  if (!solve.problem || !solve.result.hasSolution()) return arrays;
  const PathParameterData& data = solve.problem->data();
  Eigen::VectorXd a, b;
  solve.problem->unpack(solve.result.x, a, b);
  const Eigen::VectorXd s =
      Eigen::VectorXd::LinSpaced(data.num_points, 0.0, static_cast<double>(data.num_points - 1)) * data.ds +
      Eigen::VectorXd::Constant(data.num_points, data.s_begin);
  arrays.push_back(rowOf("s", s));
  arrays.push_back(rowOf("b", b));
  arrays.push_back(rowOf("a", a));
  if (solve.verification.tau_grid.size() > 0) arrays.push_back(arrayOf("tau", solve.verification.tau_grid));
  if (solve.trajectory) {
    const TimeTrajectory& motion = *solve.trajectory;
    arrays.push_back(rowOf("trajectory.t", motion.t));
    arrays.push_back(rowOf("trajectory.s", motion.s));
    arrays.push_back(rowOf("trajectory.sdot", motion.sdot));
    arrays.push_back(rowOf("trajectory.sddot", motion.sddot));
    arrays.push_back(arrayOf("trajectory.q", motion.q));
    arrays.push_back(arrayOf("trajectory.qd", motion.qd));
    arrays.push_back(arrayOf("trajectory.qdd", motion.qdd));
    arrays.push_back(arrayOf("trajectory.tau", motion.tau));
  }
  return arrays;
}

nlohmann::json profilesToJson(const std::vector<ProfileArray>& arrays) {
  nlohmann::json object = nlohmann::json::object();
  for (const ProfileArray& array : arrays) {
    nlohmann::json values = nlohmann::json::array();
    for (double v : array.values) values.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
    object[array.name] = {{"rows", array.rows}, {"cols", array.cols}, {"values", std::move(values)}};
  }
  return object;
}

std::vector<ProfileArray> profilesFromJson(const nlohmann::json& object) {
  if (!object.is_object()) throw InputError("profiles: expected an object");
  std::vector<ProfileArray> arrays;
  for (const auto& [name, item] : object.items()) {
    if (!item.is_object() || !item.contains("rows") || !item.contains("cols") || !item.contains("values") ||
        !item["rows"].is_number_integer() || !item["cols"].is_number_integer() || !item["values"].is_array()) {
      throw InputError("profiles: " + name + ": expected {rows, cols, values}");
    }
    ProfileArray array{name, item["rows"].get<int>(), item["cols"].get<int>(), {}};
    if (array.rows < 0 || array.cols < 0 ||
        item["values"].size() != static_cast<std::size_t>(array.rows) * static_cast<std::size_t>(array.cols)) {
      throw InputError("profiles: " + name + ": values do not match rows x cols");
    }
    array.values.reserve(item["values"].size());
    for (const auto& v : item["values"]) {
      array.values.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
    }
    arrays.push_back(std::move(array));
  }
  return arrays;
}

}  // namespace catchopt::experiments
