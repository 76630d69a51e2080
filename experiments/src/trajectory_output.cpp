#include "catchopt/experiments/trajectory_output.hpp"

#include <array>
#include <charconv>
#include <fstream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

std::vector<std::string> trajectoryColumns(int num_joints) {
  std::vector<std::string> columns = {"t", "s", "sdot", "sddot"};
  for (const char* name : {"q", "qd", "qdd", "tau"}) {
    for (int j = 1; j <= num_joints; ++j) columns.push_back(name + std::to_string(j));
  }
  return columns;
}

namespace {
// The shortest text that reads back as the same double (std::to_chars), so
// 0.004 is written 0.004, not 0.0040000000000000001; -0 is written 0.
void writeNumber(std::ostream& out, double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value + 0.0);
  out.write(text.data(), result.ptr - text.data());
}
}  // namespace

void writeTrajectoryCsv(std::ostream& out, const TimeTrajectory& trajectory) {
  const int nq = trajectory.numJoints();
  const std::vector<std::string> columns = trajectoryColumns(nq);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c == 0 ? "" : ",") << columns[c];
  out << "\n";
  for (int k = 0; k < trajectory.numSamples(); ++k) {
    for (const Eigen::VectorXd* v : {&trajectory.t, &trajectory.s, &trajectory.sdot, &trajectory.sddot}) {
      if (v != &trajectory.t) out << ",";
      writeNumber(out, (*v)[k]);
    }
    for (const Eigen::MatrixXd* m : {&trajectory.q, &trajectory.qd, &trajectory.qdd, &trajectory.tau}) {
      for (int j = 0; j < nq; ++j) {
        out << ",";
        writeNumber(out, (*m)(j, k));
      }
    }
    out << "\n";
  }
}

void writeTrajectoryCsv(const std::string& file, const TimeTrajectory& trajectory) {
  CheckedOutputFile out(file);
  writeTrajectoryCsv(out.stream(), trajectory);
  out.commit();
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
