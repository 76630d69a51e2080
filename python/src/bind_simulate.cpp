// catchopt._simulate(): the closed loop of `catchopt simulate`
// (docs/closed_loop.md) on a configuration's text with overrides; returns
// the summary `catchopt simulate --json` prints and the time series (one row
// per controller sample, matrices K x dof).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <vector>

#include "bindings.hpp"
#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/text_file.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "scenario_handle.hpp"

namespace catchopt::python {
namespace {

template <typename Field>
Eigen::VectorXd column(const std::vector<ClosedLoopSample>& samples, Field field) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) out[static_cast<Eigen::Index>(k)] = field(samples[k]);
  return out;
}

Eigen::MatrixXd rows(const std::vector<ClosedLoopSample>& samples, Eigen::VectorXd ClosedLoopSample::*member) {
  const Eigen::Index dof = samples.empty() ? 0 : (samples.front().*member).size();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(samples.size()), dof);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Eigen::VectorXd& value = samples[k].*member;
    if (value.size() == dof) out.row(static_cast<Eigen::Index>(k)) = value.transpose();
  }
  return out;
}

py::dict series(const std::vector<ClosedLoopSample>& samples) {
  py::dict out;
  out["t"] = column(samples, [](const ClosedLoopSample& x) { return x.t; });
  out["s_true"] = column(samples, [](const ClosedLoopSample& x) { return x.s_true; });
  out["s_estimated"] = column(samples, [](const ClosedLoopSample& x) { return x.s_estimated; });
  out["b_inter"] = column(samples, [](const ClosedLoopSample& x) { return x.b_inter; });
  out["b_init"] = column(samples, [](const ClosedLoopSample& x) { return x.b_init; });
  out["dt0"] = column(samples, [](const ClosedLoopSample& x) { return x.first_interval_dt; });
  out["solve_ms"] = column(samples, [](const ClosedLoopSample& x) { return x.solve_ms; });
  out["solve_cpu_ms"] = column(samples, [](const ClosedLoopSample& x) { return x.solve_cpu_ms; });
  out["step_ms"] = column(samples, [](const ClosedLoopSample& x) { return x.step_ms; });
  Eigen::VectorXi grid(static_cast<Eigen::Index>(samples.size())), iterations(grid.size());
  std::vector<std::string> status, mode;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    grid[static_cast<Eigen::Index>(k)] = samples[k].grid_points;
    iterations[static_cast<Eigen::Index>(k)] = samples[k].solver_iterations;
    status.push_back(samples[k].status);
    mode.push_back(samples[k].mode);
  }
  out["grid_N"] = grid;
  out["solver_iterations"] = iterations;
  out["status"] = status;
  out["mode"] = mode;
  out["q"] = rows(samples, &ClosedLoopSample::q);
  out["qd"] = rows(samples, &ClosedLoopSample::qd);
  out["q_ref"] = rows(samples, &ClosedLoopSample::q_ref);
  out["qd_ref"] = rows(samples, &ClosedLoopSample::qd_ref);
  out["tau_ff"] = rows(samples, &ClosedLoopSample::tau_ff);
  out["tau_applied"] = rows(samples, &ClosedLoopSample::tau_applied);
  out["tau_nlp"] = rows(samples, &ClosedLoopSample::tau_nlp);
  out["qd_error"] = rows(samples, &ClosedLoopSample::qd_error);
  return out;
}

py::tuple simulate(const py::object& config, const py::kwargs& overrides) {
  std::string text, source, base_dir;
  if (py::isinstance<ScenarioHandle>(config)) {
    const ScenarioHandle& handle = config.cast<const ScenarioHandle&>();
    text = handle.text;
    source = handle.source;
    base_dir = handle.base_dir;
  } else {
    source = py::str(config).cast<std::string>();
    text = readTextFile(source);
    base_dir = std::filesystem::path(source).parent_path().string();
  }
  const CatchSimulationConfig simulation =
      parseCatchSimulationConfig(applyOverrides(text, overrides), source, base_dir.empty() ? "." : base_dir);
  if (std::string error; !simulation.loop.IsValid(&error)) throw InputError("simulate: " + error);
  ClosedLoopResult result;
  {
    py::gil_scoped_release release;
    const auto lock = lockBackend(simulation.solver);
    result = simulateCatch(simulation);
  }
  return py::make_tuple(jsonToPython(closedLoopSummaryJson(result.summary, -1)), series(result.samples));
}

}  // namespace

void bindSimulate(py::module_& module) {
  module.def("_simulate", &simulate, py::arg("config"),
             "(summary dict, time series dict) of the closed loop of a configuration file or Scenario");
}

}  // namespace catchopt::python
