#include "catchopt/experiments/trajectory_output.hpp"

#include <fstream>
#include <limits>

#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

std::vector<std::string> trajectoryColumns(int num_joints) {
  std::vector<std::string> columns = {"t", "s", "sdot", "sddot"};
  for (const char* name : {"q", "qd", "qdd", "tau"}) {
    for (int j = 1; j <= num_joints; ++j) columns.push_back(name + std::to_string(j));
  }
  return columns;
}

void writeTrajectoryCsv(std::ostream& out, const TimeTrajectory& trajectory) {
  const int nq = trajectory.numJoints();
  const std::vector<std::string> columns = trajectoryColumns(nq);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c == 0 ? "" : ",") << columns[c];
  out << "\n";
  out.precision(std::numeric_limits<double>::max_digits10);
  for (int k = 0; k < trajectory.numSamples(); ++k) {
    out << trajectory.t[k] << "," << trajectory.s[k] << "," << trajectory.sdot[k] << "," << trajectory.sddot[k];
    for (const Eigen::MatrixXd* m : {&trajectory.q, &trajectory.qd, &trajectory.qdd, &trajectory.tau}) {
      for (int j = 0; j < nq; ++j) out << "," << (*m)(j, k);
    }
    out << "\n";
  }
}

void writeTrajectoryCsv(const std::string& file, const TimeTrajectory& trajectory) {
  std::ofstream out(file);
  if (!out) throw InputError(file + ": cannot write the trajectory");
  writeTrajectoryCsv(out, trajectory);
  out.flush();
  if (!out) throw InputError(file + ": cannot write the trajectory");
}

nlohmann::json trajectoryJson(const TimeTrajectory& trajectory, bool with_samples) {
  nlohmann::json out;
  out["sample_rate_hz"] = trajectory.sample_rate;
  out["num_samples"] = trajectory.numSamples();
  out["duration_s"] = trajectory.duration();
  out["columns"] = trajectoryColumns(trajectory.numJoints());
  if (!with_samples) return out;
  auto list = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  auto rows = [&](const Eigen::MatrixXd& m) {
    nlohmann::json samples = nlohmann::json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) samples.push_back(list(m.col(k)));
    return samples;
  };
  out["t"] = list(trajectory.t);
  out["s"] = list(trajectory.s);
  out["sdot"] = list(trajectory.sdot);
  out["sddot"] = list(trajectory.sddot);
  out["q"] = rows(trajectory.q);
  out["qd"] = rows(trajectory.qd);
  out["qdd"] = rows(trajectory.qdd);
  out["tau"] = rows(trajectory.tau);
  return out;
}

}  // namespace catchopt::experiments
