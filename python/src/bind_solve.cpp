// catchopt.solve() -> Result, and catchopt.feasibility() (docs/python.md#solve).
// The GIL is released while the scenario is solved; backends that are not
// thread-safe hold serialBackendMutex() (bindings.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/feasibility_run.hpp"
#include "catchopt/experiments/scenario_run.hpp"
#include "catchopt/problems/time_trajectory.hpp"
#include "scenario_handle.hpp"

namespace catchopt::python {
namespace {

using Vector = Eigen::VectorXd;

struct Result {
  std::shared_ptr<const experiments::ScenarioSolve> solve;
  ScenarioHandle scenario;
};

/// The backends a scenario runs: its solver, and a smooth path's smoothing solver.
std::unique_lock<std::mutex> lockScenarioBackends(const experiments::Scenario& scenario) {
  const bool smooth_serial = scenario.path.kind == "smooth" && needsSerialBackend(scenario.path.smoothing_solver);
  return lockBackend(smooth_serial ? scenario.path.smoothing_solver : scenario.solver);
}

/// A Scenario, or a configuration file's path, with the keyword overrides.
ScenarioHandle scenarioArgument(const py::object& scenario, const py::dict& overrides) {
  if (py::isinstance<ScenarioHandle>(scenario)) return scenario.cast<const ScenarioHandle&>().withOverrides(overrides);
  return ScenarioHandle::load(py::str(scenario).cast<std::string>(), overrides);
}

/// The explicit keywords of solve() and feasibility() join the overrides (None: the scenario's).
py::dict mergedOverrides(const py::kwargs& overrides, std::initializer_list<std::pair<const char*, py::object>> named) {
  py::dict out;
  for (const auto& [key, value] : overrides) out[key] = value;
  for (const auto& [key, value] : named) {
    if (!value.is_none()) out[key] = value;
  }
  return out;
}

Result solve(const py::object& scenario_argument, const py::object& objective, const py::object& solver,
             const py::object& N, const std::vector<std::string>& solver_options, bool oracle, const py::kwargs& overrides) {
  ScenarioHandle scenario =
      scenarioArgument(scenario_argument, mergedOverrides(overrides, {{"objective", objective}, {"solver", solver}, {"N", N}}));
  experiments::ScenarioRunOptions options;
  options.with_oracle = oracle;
  options.solver_options = solver_options;
  std::shared_ptr<experiments::ScenarioSolve> solve;
  {
    py::gil_scoped_release release;
    const auto lock = lockScenarioBackends(scenario.scenario);
    solve = std::make_shared<experiments::ScenarioSolve>(experiments::solveScenario(scenario.scenario, options));
  }
  solve->summary["config"] = scenario.source;
  return {solve, std::move(scenario)};
}

/// (a, b) of the solution; empty arrays when the backend returned none.
std::pair<Vector, Vector> profiles(const Result& result) {
  Vector a, b;
  if (result.solve->result.hasSolution()) result.solve->problem->unpack(result.solve->result.x, a, b);
  return {a, b};
}

Vector gridPoints(const Result& result) {
  const PathParameterData& data = result.solve->problem->data();
  return Vector::LinSpaced(data.num_points, data.s_begin, 1.0);
}

py::dict trajectory(const Result& result, double sample_rate) {
  const experiments::ScenarioSolve& solve = *result.solve;
  if (!solve.result.isOptimal()) {
    throw std::runtime_error("no trajectory: the solve's status is " + std::string(toString(solve.result.status)));
  }
  TrajectorySamplingOptions sampling;
  sampling.sample_rate = sample_rate;
  if (std::string error; !sampling.IsValid(&error)) throw InputError("sample_rate: " + error);
  TimeTrajectory samples;
  {
    py::gil_scoped_release release;
    const Model model = result.scenario.scenario.robot.loadModel();
    const auto path = experiments::makeScenarioPath(result.scenario.scenario, model);
    samples = sampleTrajectory(model, *path, solve.problem->data(), profiles(result).second, sampling);
  }
  py::dict out;
  out["t"] = samples.t;
  out["s"] = samples.s;
  out["sdot"] = samples.sdot;
  out["sddot"] = samples.sddot;
  out["q"] = Eigen::MatrixXd(samples.q.transpose());
  out["qd"] = Eigen::MatrixXd(samples.qd.transpose());
  out["qdd"] = Eigen::MatrixXd(samples.qdd.transpose());
  out["tau"] = Eigen::MatrixXd(samples.tau.transpose());
  return out;
}

py::object feasibility(const py::object& scenario_argument, const py::object& N, const py::object& b_init,
                       const py::kwargs& overrides) {
  const ScenarioHandle scenario = scenarioArgument(scenario_argument, mergedOverrides(overrides, {{"N", N}, {"b_init", b_init}}));
  nlohmann::json out;
  {
    py::gil_scoped_release release;
    out = experiments::scenarioFeasibility(scenario.scenario);
  }
  out["config"] = scenario.source;
  return jsonToPython(out.dump());
}

/// The benchmark's baseline (benchmarks/python/bench_python.py): the wall
/// time [ms] of each of repeats solveScenario calls made from C++, with what
/// solve() does around the call left out.
std::vector<double> timeCppSolves(const ScenarioHandle& scenario, int repeats) {
  if (repeats < 1) throw InputError("repeats: expected >= 1");
  std::vector<double> times;
  py::gil_scoped_release release;
  const auto lock = lockScenarioBackends(scenario.scenario);
  experiments::ScenarioRunOptions options;
  options.with_oracle = false;
  for (int k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const experiments::ScenarioSolve solve = experiments::solveScenario(scenario.scenario, options);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return times;
}

}  // namespace

void bindSolve(py::module_& module) {
  py::class_<Result>(module, "Result", "A verified solve (docs/python.md#result)")
      .def_property_readonly("status", [](const Result& r) { return std::string(toString(r.solve->result.status)); })
      .def_property_readonly("message", [](const Result& r) { return r.solve->result.message; })
      .def_property_readonly("solver", [](const Result& r) { return r.solve->result.solver; })
      .def_property_readonly("solver_status", [](const Result& r) { return r.solve->result.solver_status; })
      .def_property_readonly("T", [](const Result& r) { return r.solve->verification.duration; }, "duration [s]")
      .def_property_readonly("E", [](const Result& r) { return r.solve->verification.energy; }, "energy [s]")
      .def_property_readonly("objective_value", [](const Result& r) { return r.solve->result.objective_value; })
      .def_property_readonly("iterations", [](const Result& r) { return r.solve->result.iterations; })
      .def_property_readonly("solve_ms", [](const Result& r) { return r.solve->result.solve_ms; })
      .def_property_readonly("max_torque_violation", [](const Result& r) { return r.solve->verification.max_torque_violation; })
      .def_property_readonly("verified", [](const Result& r) { return r.solve->verification.passed; })
      .def_property_readonly("s", &gridPoints, "grid points s_i, dim N")
      .def_property_readonly("b", [](const Result& r) { return profiles(r).second; }, "b_i = s'(s_i)^2, dim N")
      .def_property_readonly("a", [](const Result& r) { return profiles(r).first; }, "a_i = s'' on interval i, dim N - 1")
      .def_property_readonly("tau", [](const Result& r) { return Eigen::MatrixXd(r.solve->verification.tau_grid.transpose()); },
                             "torque at the grid points, N x dof [N m]")
      .def_property_readonly("tau_mid", [](const Result& r) { return Eigen::MatrixXd(r.solve->verification.tau_mid.transpose()); },
                             "torque at the interval midpoints, (N - 1) x dof [N m]")
      .def_property_readonly("dt", [](const Result& r) { return Vector(r.solve->verification.dt); }, "interval times, dim N - 1 [s]")
      .def_property_readonly("scenario", [](const Result& r) { return r.scenario; })
      .def("trajectory", &trajectory, py::arg("sample_rate") = 1000.0,
           "the optimum resampled in time: dict of t, s, sdot, sddot (K) and q, qd, qdd, tau (K x dof)")
      .def("to_dict", [](const Result& r) { return jsonToPython(r.solve->summary.dump()); },
           "the object `catchopt solve --json` prints")
      .def("__repr__", [](const Result& r) {
        return "<catchopt.Result " + std::string(toString(r.solve->result.status)) + " " + r.solve->result.solver +
               ", T = " + std::to_string(r.solve->verification.duration) + " s>";
      });
  module.def("solve", &solve, py::arg("scenario"), py::arg("objective") = py::none(), py::arg("solver") = py::none(),
             py::arg("N") = py::none(), py::arg("solver_options") = std::vector<std::string>{}, py::arg("oracle") = false,
             "Solves a Scenario (or a configuration file); keywords override its keys");
  module.def("_time_cpp_solves", &timeCppSolves, py::arg("scenario"), py::arg("repeats"));
  module.def("_feasibility", &feasibility, py::arg("scenario"), py::arg("N") = py::none(), py::arg("b_init") = py::none());
}

}  // namespace catchopt::python
