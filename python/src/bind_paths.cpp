// catchopt paths (docs/python.md#paths): one constructor per path kind of
// the `path:` section (path_config.hpp), each built by makePath exactly as a
// configuration's, so a path leaving the robot's joint ranges is refused
// with the same message; and path_from_config() for a file's section.
// q(s), dq(s), ddq(s) take a number (-> dof array) or an array of K values
// (-> K x dof array).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "catchopt/core/geometric_path.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/document_path.hpp"
#include "catchopt/experiments/path_config.hpp"
#include "catchopt/experiments/scenario.hpp"
#include "robot.hpp"
#include "scenario_handle.hpp"

namespace catchopt::python {
namespace {

using Vector = Eigen::VectorXd;
using OptionalVector = std::optional<Vector>;

struct Path {
  std::string kind;
  std::shared_ptr<const GeometricPath> path;
};

enum class Derivative { kValue, kFirst, kSecond };

py::object evaluate(const Path& path, const py::array_t<double, py::array::forcecast>& s, Derivative which) {
  const int dof = path.path->dof();
  Vector q(dof), dq(dof), ddq(dof);
  const Vector& chosen = which == Derivative::kValue ? q : (which == Derivative::kFirst ? dq : ddq);
  if (s.ndim() == 0) {
    path.path->evaluate(s.at(), q, dq, ddq);
    return py::cast(Vector(chosen));
  }
  if (s.ndim() != 1) throw InputError("s: expected a number or a 1-D array");
  Eigen::MatrixXd out(s.shape(0), dof);
  const auto values = s.unchecked<1>();
  for (py::ssize_t k = 0; k < s.shape(0); ++k) {
    path.path->evaluate(values(k), q, dq, ddq);
    out.row(k) = chosen.transpose();
  }
  return py::cast(out);
}

experiments::PathConfig config(const std::string& kind) {
  experiments::PathConfig out;
  out.kind = kind;
  out.source = "python";
  return out;
}

Path make(const Robot& robot, const experiments::PathConfig& path_config) {
  std::shared_ptr<const GeometricPath> path;
  {
    py::gil_scoped_release release;
    const auto lock = lockBackend(path_config.kind == "smooth" ? path_config.smoothing_solver : "");
    path = experiments::makePath(path_config, *robot.model);
  }
  return {path_config.kind, path};
}

Path cubic(const Robot& robot, const Vector& q_init, const Vector& q_catch, const Eigen::Vector2d& tangent_factors,
           const OptionalVector& dq_start, const OptionalVector& dq_end) {
  experiments::PathConfig c = config("cubic");
  c.q_init = q_init;
  c.q_catch = q_catch;
  c.tangent_factors = tangent_factors;
  if (dq_start.has_value() != dq_end.has_value()) throw InputError("dq_start and dq_end: give both or neither");
  c.dq_start = dq_start;
  c.dq_end = dq_end;
  return make(robot, c);
}

Path quartic(const Robot& robot, const Vector& q_init, const Vector& q_catch, double s_now,
             const OptionalVector& q_catch_previous, int num_samples, const Eigen::Vector2d& tangent_factors) {
  experiments::PathConfig c = config("quartic");
  c.q_init = q_init;
  c.q_catch = q_catch;
  c.s_now = s_now;
  c.q_catch_previous = q_catch_previous;
  c.num_samples = num_samples;
  c.tangent_factors = tangent_factors;
  return make(robot, c);
}

Path smooth(const Robot& robot, const Vector& q_init, const Vector& q_catch, int num_points, double weight_gravity,
            double weight_velocity, double weight_acceleration, const std::string& solver) {
  experiments::PathConfig c = config("smooth");
  c.q_init = q_init;
  c.q_catch = q_catch;
  c.smoothing.num_points = num_points;
  c.smoothing.weight_gravity = weight_gravity;
  c.smoothing.weight_velocity = weight_velocity;
  c.smoothing.weight_acceleration = weight_acceleration;
  if (std::string error; !c.smoothing.IsValid(&error)) throw InputError("smooth path: " + error);
  c.smoothing_solver = solver;
  return make(robot, c);
}

Path waypoints(const Robot& robot, const Eigen::MatrixXd& points, const OptionalVector& s,
               const OptionalVector& dq_start, const OptionalVector& dq_end) {
  experiments::PathConfig c = config("waypoints");
  c.points = points;
  if (s) c.knots = *s;
  c.dq_start = dq_start;
  c.dq_end = dq_end;
  return make(robot, c);
}

Path samples(const Robot& robot, const Vector& s, const Eigen::MatrixXd& q) {
  experiments::PathConfig c = config("samples");
  c.points = q;
  c.knots = s;
  return make(robot, c);
}

/// The path section of a Scenario or of a configuration file (any file with
/// a path section: experiments/path.yaml needs no problem), as `catchopt path`.
Path fromConfig(const py::object& scenario_or_file) {
  const experiments::ConfigDocument document =
      py::isinstance<ScenarioHandle>(scenario_or_file)
          ? experiments::parseConfig(scenario_or_file.cast<const ScenarioHandle&>().text,
                                     scenario_or_file.cast<const ScenarioHandle&>().source,
                                     scenario_or_file.cast<const ScenarioHandle&>().base_dir)
          : experiments::loadConfig(py::str(scenario_or_file).cast<std::string>());
  document.require({"path"}, "path");
  const experiments::PathConfig section = experiments::readPathConfig(document.section("path"), document.baseDir());
  std::shared_ptr<const GeometricPath> path;
  {
    py::gil_scoped_release release;
    const auto lock = lockBackend(section.kind == "smooth" ? section.smoothing_solver : "");
    path = experiments::documentPath(document);
  }
  return {section.kind, path};
}

}  // namespace

void bindPaths(py::module_& module) {
  py::class_<Path>(module, "Path", "A joint path q(s), s in [0, 1] (docs/paths.md)")
      .def_property_readonly("kind", [](const Path& p) { return p.kind; })
      .def_property_readonly("dof", [](const Path& p) { return p.path->dof(); })
      .def("q", [](const Path& p, const py::array_t<double, py::array::forcecast>& s) { return evaluate(p, s, Derivative::kValue); },
           py::arg("s"), "q(s) [rad]: dof array for a number, K x dof for K values")
      .def("dq", [](const Path& p, const py::array_t<double, py::array::forcecast>& s) { return evaluate(p, s, Derivative::kFirst); },
           py::arg("s"), "dq/ds")
      .def("ddq", [](const Path& p, const py::array_t<double, py::array::forcecast>& s) { return evaluate(p, s, Derivative::kSecond); },
           py::arg("s"), "d2q/ds2")
      .def("__repr__", [](const Path& p) { return "<catchopt.Path " + p.kind + ", " + std::to_string(p.path->dof()) + " joints>"; });
  const Eigen::Vector2d default_factors(0.5, 1.5);
  module.def("CubicPath", &cubic, py::arg("robot"), py::arg("q_init"), py::arg("q_catch"),
             py::arg("tangent_factors") = default_factors, py::arg("dq_start") = py::none(), py::arg("dq_end") = py::none(),
             "Hermite cubic from q_init to q_catch (path kind cubic)");
  module.def("QuarticPath", &quartic, py::arg("robot"), py::arg("q_init"), py::arg("q_catch"), py::arg("s_now") = 0.0,
             py::arg("q_catch_previous") = py::none(), py::arg("num_samples") = 50,
             py::arg("tangent_factors") = default_factors, "the regenerated quartic (path kind quartic)");
  module.def("SmoothPath", &smooth, py::arg("robot"), py::arg("q_init"), py::arg("q_catch"), py::arg("num_points") = 50,
             py::arg("weight_gravity") = 0.01, py::arg("weight_velocity") = 1.0, py::arg("weight_acceleration") = 1e-3,
             py::arg("solver") = "ceres", "the path-smoothing heuristic's spline (path kind smooth)");
  module.def("WaypointPath", &waypoints, py::arg("robot"), py::arg("waypoints"), py::arg("s") = py::none(),
             py::arg("dq_start") = py::none(), py::arg("dq_end") = py::none(),
             "C2 spline through the rows of waypoints (K x dof), knots at chord length unless s (path kind waypoints)");
  module.def("SampledPath", &samples, py::arg("robot"), py::arg("s"), py::arg("q"),
             "C2 spline through a dense table q(s) (path kind samples)");
  module.def("path_from_config", &fromConfig, py::arg("scenario_or_file"),
             "the path of a Scenario's or a file's path section (q_catch from a ball section when there is one)");
}

}  // namespace catchopt::python
