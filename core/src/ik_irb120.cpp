#include <cmath>
#include <complex>
#include <numbers>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/kinematics/irb120_inverse_kinematics.hpp"
#include "catchopt/core/model.hpp"

namespace catchopt {

namespace {
constexpr double kGeometryTolerance = 1e-9;
constexpr double kPi = std::numbers::pi;

double wrapAngle(double angle) { return std::remainder(angle, 2.0 * kPi); }

// Every value angle + 2 pi k inside [lower, upper].
std::vector<double> inLimits(double angle, double lower, double upper) {
  std::vector<double> values;
  const double base = wrapAngle(angle);
  for (int k = -3; k <= 3; ++k) {
    const double value = base + 2.0 * kPi * k;
    if (value >= lower - 1e-12 && value <= upper + 1e-12) values.push_back(std::clamp(value, lower, upper));
  }
  return values;
}

// (z, x) of a translation as the complex number z + i x: a rotation Ry(t) about
// y is then multiplication by exp(i t), which turns the arm-plane geometry
// into the law of cosines on complex numbers.
std::complex<double> armPlane(const Eigen::Vector3d& v) { return {v.z(), v.x()}; }

// (q4, q5, q6) of the spherical wrist for R36 = Rx(q4) Ry(q5) Rx(q6):
// R00 = c5, R10 = s4 s5, R20 = -c4 s5, R01 = s5 s6, R02 = s5 c6. Two flips
// of q5 in general; at the singularity q5 = 0 or pi only q4 -/+ q6 is fixed,
// and the current q4 is kept.
std::vector<Eigen::Vector3d> wristAngles(const Eigen::Matrix3d& r36, const Eigen::VectorXd& q_current) {
  const double s5_abs = std::hypot(r36(1, 0), r36(2, 0));
  std::vector<Eigen::Vector3d> wrists;
  if (s5_abs < 1e-10) {
    const double q4 = q_current(3);
    if (r36(0, 0) > 0.0) {  // q5 = 0: R = Rx(q4 + q6)
      wrists.emplace_back(q4, 0.0, std::atan2(-r36(1, 2), r36(1, 1)) - q4);
    } else {  // q5 = pi: R11 = cos(q4 - q6), R12 = sin(q4 - q6)
      wrists.emplace_back(q4, kPi, q4 - std::atan2(r36(1, 2), r36(1, 1)));
    }
  } else {
    for (double flip : {1.0, -1.0}) {
      const double q5 = std::atan2(flip * s5_abs, r36(0, 0));
      const double q4 = std::atan2(flip * r36(1, 0), -flip * r36(2, 0));
      const double q6 = std::atan2(flip * r36(0, 1), flip * r36(0, 2));
      wrists.emplace_back(q4, q5, q6);
    }
  }
  return wrists;
}

// Adds to solutions every configuration raw + 2 pi k (per joint) within the
// joint limits, the Cartesian product of the in-limit values of each joint,
// skipping ones already known.
void addWithinLimits(const double (&raw)[6], const Model& robot, std::vector<Eigen::VectorXd>& solutions) {
  std::vector<std::vector<double>> values(6);
  for (int j = 0; j < 6; ++j) values[j] = inLimits(raw[j], robot.position_lower(j), robot.position_upper(j));
  std::vector<Eigen::VectorXd> partial(1, Eigen::VectorXd(6));
  for (int j = 0; j < 6; ++j) {
    std::vector<Eigen::VectorXd> extended;
    for (const auto& head : partial) {
      for (double value : values[j]) {
        Eigen::VectorXd next = head;
        next(j) = value;
        extended.push_back(next);
      }
    }
    partial = std::move(extended);
  }
  for (const auto& solution : partial) {
    bool duplicate = false;
    for (const auto& known : solutions) duplicate = duplicate || (known - solution).norm() < 1e-9;
    if (!duplicate) solutions.push_back(solution);
  }
}
}  // namespace

bool Irb120InverseKinematics::applies(const Model& model, std::string* reason) {
  const auto fail = [reason](std::string_view message) { return failValidation(reason, message); };
  if (model.nq != 6) return fail("the closed form needs 6 joints, the model has " + std::to_string(model.nq));
  if (model.tool_body != 6) return fail("the tool frame (link " + quotedText(model.tool_link) + ") is not fixed to link 6");
  const Eigen::Vector3d expected_axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                            Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int i = 0; i < 6; ++i) {
    if ((model.joint_axes[i] - expected_axes[i]).norm() > kGeometryTolerance) {
      return fail("joint " + std::to_string(i + 1) + " axis differs from the IRB 120's (z, y, y, x, y, x)");
    }
    if ((model.joint_placements[i].linear() - Eigen::Matrix3d::Identity()).norm() > kGeometryTolerance) {
      return fail("joint " + std::to_string(i + 1) + " frame is rotated at q = 0");
    }
  }
  auto offset = [&](int i) { return model.joint_placements[i].translation(); };
  if (offset(0).head<2>().norm() > kGeometryTolerance || offset(1).head<2>().norm() > kGeometryTolerance) {
    return fail("joints 1 and 2 must lie on the base z axis");
  }
  if (std::abs(offset(2).y()) > kGeometryTolerance || std::abs(offset(3).y()) > kGeometryTolerance) {
    return fail("joints 3 and 4 must lie in the arm plane");
  }
  if (offset(4).tail<2>().norm() > kGeometryTolerance || offset(5).tail<2>().norm() > kGeometryTolerance) {
    return fail("the wrist is not spherical (joints 5 and 6 must be offset along x only)");
  }
  return true;
}

Irb120InverseKinematics::Irb120InverseKinematics(const Model& model) : InverseKinematics(model) {
  std::string reason;
  if (!applies(model, &reason)) {
    throw InputError("robot " + quotedText(model.name) + " does not have the IRB 120's geometry that the closed-form inverse "
                     "kinematics needs: " + reason);
  }
  const auto& p = model.joint_placements;
  shoulder_height_ = p[0].translation().z() + p[1].translation().z();
  upper_arm_ = Eigen::Vector2d(p[2].translation().z(), p[2].translation().x());
  // Joint 5's offset lies on joint 4's x axis, so q4 does not move the wrist centre.
  forearm_ = Eigen::Vector2d(p[3].translation().z(), p[3].translation().x() + p[4].translation().x());
  wrist_offset_ = p[5].translation().x();
}

void Irb120InverseKinematics::solveImpl(const Eigen::Isometry3d& target, const Eigen::VectorXd& q_current,
                                        IkResult& result) const {
  const Model& robot = model();
  // The closed form places link 6; the target is the tool frame's pose.
  const bool tool_is_link6 = robot.tool_placement.matrix() == Eigen::Matrix4d::Identity();
  const Eigen::Isometry3d link6 = tool_is_link6 ? target : target * robot.tool_placement.inverse();
  const Eigen::Matrix3d& rotation = link6.linear();
  const Eigen::Vector3d wrist = link6.translation() - wrist_offset_ * rotation.col(0);

  const std::complex<double> upper(upper_arm_(0), upper_arm_(1));
  const std::complex<double> fore(forearm_(0), forearm_(1));
  const double radial = wrist.head<2>().norm();
  const double height = wrist.z() - shoulder_height_;
  const double reach_squared = radial * radial + height * height;
  // Law of cosines: |w|^2 = |u|^2 + |f|^2 + 2 |u||f| cos(q3 + delta).
  const double delta = std::arg(fore) - std::arg(upper);
  const double cosine = (reach_squared - std::norm(upper) - std::norm(fore)) / (2.0 * std::abs(upper) * std::abs(fore));
  if (std::abs(cosine) > 1.0 + 1e-12) {
    const double reach = std::sqrt(reach_squared);
    result.reason = "wrist centre " + std::to_string(reach) + " m from the shoulder is outside the reachable shell [" +
                    std::to_string(std::abs(std::abs(upper) - std::abs(fore))) + ", " +
                    std::to_string(std::abs(upper) + std::abs(fore)) + "] m";
    return;
  }
  const double elbow = std::acos(std::clamp(cosine, -1.0, 1.0));

  // Shoulder branches; on the base axis q1 is free and the current one is kept.
  std::vector<double> q1_values;
  if (radial < 1e-12) {
    q1_values = {q_current(0), q_current(0) + kPi};
  } else {
    const double q1 = std::atan2(wrist.y(), wrist.x());
    q1_values = {q1, q1 + kPi};
  }

  int candidates = 0;
  for (double q1 : q1_values) {
    const Eigen::Matrix3d r01 = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d wrist_in_1 = r01.transpose() * (wrist - Eigen::Vector3d(0, 0, shoulder_height_));
    const std::complex<double> w = armPlane(wrist_in_1);
    for (double sign : {1.0, -1.0}) {
      const double q3 = sign * elbow - delta;
      const std::complex<double> arm = upper + std::polar(1.0, q3) * fore;
      const double q2 = std::arg(w) - std::arg(arm);
      const Eigen::Matrix3d r03 = r01 * Eigen::AngleAxisd(q2 + q3, Eigen::Vector3d::UnitY()).matrix();
      const Eigen::Matrix3d r36 = r03.transpose() * rotation;
      const std::vector<Eigen::Vector3d> wrists = wristAngles(r36, q_current);
      for (const Eigen::Vector3d& wrist_angles : wrists) {
        const double raw[6] = {q1, q2, q3, wrist_angles(0), wrist_angles(1), wrist_angles(2)};
        ++candidates;
        addWithinLimits(raw, robot, result.solutions);
      }
    }
  }
  if (result.solutions.empty()) {
    result.reason = "the pose is reachable only outside the joint limits (" + std::to_string(candidates) +
                    " closed-form branches, none within the limits)";
  }
}

}  // namespace catchopt
