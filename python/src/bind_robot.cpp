// catchopt.Robot (docs/python.md#robot): the model's figures and its
// dynamics at one state; vectors are float64 arrays of length dof.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>

#include "bindings.hpp"
#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "robot.hpp"

namespace catchopt::python {
namespace {

using Vector = Eigen::VectorXd;

void checkSize(const Robot& robot, const Vector& v, const char* name) {
  if (v.size() != robot.model->nq) {
    throw InputError(std::string(name) + ": expected " + std::to_string(robot.model->nq) + " values, got " +
                     std::to_string(v.size()));
  }
}

Vector inverseDynamics(const Robot& robot, const Vector& q, const Vector& qd, const Vector& qdd) {
  checkSize(robot, q, "q");
  checkSize(robot, qd, "qd");
  checkSize(robot, qdd, "qdd");
  Data data(*robot.model);
  rnea(*robot.model, data, q, qd, qdd);
  return data.tau;
}

Eigen::MatrixXd massMatrix(const Robot& robot, const Vector& q) {
  checkSize(robot, q, "q");
  Data data(*robot.model);
  crba(*robot.model, data, q);
  return data.M;
}

Vector gravity(const Robot& robot, const Vector& q) {
  checkSize(robot, q, "q");
  Data data(*robot.model);
  computeGravity(*robot.model, data, q);
  return data.g;
}

Vector friction(const Robot& robot, const Vector& qd) {
  checkSize(robot, qd, "qd");
  Data data(*robot.model);
  computeFriction(*robot.model, data, qd);
  return data.friction;
}

Eigen::Matrix4d forwardKinematics(const Robot& robot, const Vector& q) {
  checkSize(robot, q, "q");
  Data data(*robot.model);
  forwardKinematics(*robot.model, data, q);
  return toolPlacement(*robot.model, data).matrix();
}

}  // namespace

void bindRobot(py::module_& module) {
  py::class_<Robot>(module, "Robot", "A robot: its URDF model and description (docs/model.md)")
      .def(py::init(&Robot::resolve), py::arg("name_or_path"),
           "A shipped robot's name (irb120, planar3), a robot YAML or a URDF file")
      .def_property_readonly("name", [](const Robot& r) { return r.description.name; })
      .def_property_readonly("urdf_path", [](const Robot& r) { return r.description.urdf_path; })
      .def_property_readonly("dof", [](const Robot& r) { return r.model->nq; })
      .def_property_readonly("joint_names", [](const Robot& r) { return r.model->joint_names; })
      .def_property_readonly("tool_link", [](const Robot& r) { return r.model->tool_link; })
      .def_property_readonly("torque_limits", [](const Robot& r) { return Vector(r.model->effort_limit); },
                             "peak torque limits [N m] (URDF effort)")
      .def_property_readonly("velocity_limits", [](const Robot& r) { return Vector(r.model->velocity_limit); },
                             "joint speed limits [rad/s]")
      .def_property_readonly("position_lower", [](const Robot& r) { return Vector(r.model->position_lower); })
      .def_property_readonly("position_upper", [](const Robot& r) { return Vector(r.model->position_upper); })
      .def_property_readonly("holding_torque_limits",
                             [](const Robot& r) -> std::optional<Vector> { return r.description.holding_torque_limits; })
      .def("inverse_dynamics", &inverseDynamics, py::arg("q"), py::arg("qd"), py::arg("qdd"),
           "tau = M(q) qdd + C(q, qd) qd + g(q) [N m], rigid body only (friction(qd) apart)",
           py::call_guard<py::gil_scoped_release>())
      .def("mass_matrix", &massMatrix, py::arg("q"), "M(q), dof x dof, armature on the diagonal")
      .def("gravity", &gravity, py::arg("q"), "g(q) [N m]")
      .def("friction", &friction, py::arg("qd"), "Coulomb and viscous friction torques at qd [N m]")
      .def("forward_kinematics", &forwardKinematics, py::arg("q"),
           "4x4 homogeneous pose of the tool frame in the base frame [m]")
      .def("__repr__", [](const Robot& r) {
        return "<catchopt.Robot " + r.description.name + ", " + std::to_string(r.model->nq) + " joints>";
      });
}

}  // namespace catchopt::python
