#include "catchopt/core/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "catchopt/core/robots_folder.hpp"
#include "urdf_numbers.hpp"
#include "urdf_structure.hpp"


namespace catchopt {

namespace {

// urdfdom reports problems through console_bridge (on stderr by default);
// this handler collects the errors so that they become the ModelError
// message instead (urdfdom's first error is often the low-level one, a later
// one names the element).
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

std::mutex& consoleMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& element, const std::string& problem) const {
    throw ModelError(source_ + ": " + element + ": " + problem);
  }

  Eigen::Isometry3d pose(const urdf::Pose& pose, const std::string& element) const {
    const double values[] = {pose.position.x, pose.position.y, pose.position.z, pose.rotation.x,
                             pose.rotation.y, pose.rotation.z, pose.rotation.w};
    for (double v : values) {
      if (!std::isfinite(v)) fail(element, "<origin> has a non-finite number");
    }
    Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    if (!(rotation.norm() > 0.5)) fail(element, "<origin> has an invalid rotation");
    rotation.normalize();
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() = rotation.toRotationMatrix();
    transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return transform;
  }

  /// Adds the link's <inertial> (checked) to the body whose frame is
  /// body_from_link away; a missing <inertial> is an error only if required.
  void addInertial(const urdf::Link& link, const Eigen::Isometry3d& body_from_link, bool required) {
    const std::string element = "link " + quotedText(link.name);
    if (!link.inertial) {
      if (required) fail(element, "has no <inertial> (a link moved by a joint needs mass and inertia)");
      return;
    }
    const urdf::Inertial& in = *link.inertial;
    const double numbers[] = {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
    for (double v : numbers) {
      if (!std::isfinite(v)) fail(element, "<inertial> has a non-finite number");
    }
    if (!(in.mass > 0.0)) fail(element, "<inertial><mass> must be positive (got " + format(in.mass) + ")");
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
    const Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
    if (!(moments[0] > 0.0)) fail(element, "<inertial><inertia> is not positive definite");
    // A rigid body's principal moments obey the triangle inequality
    // (I_a + I_b >= I_c); a small relative slack admits rounded data.
    if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
      fail(element, "<inertial><inertia> violates the triangle inequality of principal moments");
    }
    const Eigen::Isometry3d body_from_inertial = body_from_link * pose(in.origin, element + " <inertial>");
    const Eigen::Vector3d c = body_from_inertial.translation();
    const Eigen::Matrix3d R = body_from_inertial.linear();
    // Parallel-axis theorem: inertia about the body origin.
    mass_ += in.mass;
    first_moment_ += in.mass * c;
    inertia_about_origin_ += R * inertia * R.transpose() +
                             in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }

  /// Closes the current body: returns its inertia about its centre of mass.
  BodyInertia takeBody() {
    BodyInertia body;
    body.mass = mass_;
    if (mass_ > 0.0) {
      body.com = first_moment_ / mass_;
      body.inertia = inertia_about_origin_ -
                     mass_ * (body.com.squaredNorm() * Eigen::Matrix3d::Identity() - body.com * body.com.transpose());
    }
    mass_ = 0.0;
    first_moment_.setZero();
    inertia_about_origin_.setZero();
    return body;
  }

  void addJoint(Model& model, const urdf::Joint& joint, const Eigen::Isometry3d& placement) const {
    const std::string element = "joint " + quotedText(joint.name);
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) fail(element, "<axis> must be a finite non-zero vector");
    if (!joint.limits) fail(element, "has no <limit>");
    const urdf::JointLimits& limit = *joint.limits;
    for (double v : {limit.lower, limit.upper, limit.velocity, limit.effort}) {
      if (!std::isfinite(v)) fail(element, "<limit> has a non-finite number");
    }
    if (!(limit.lower < limit.upper)) {
      fail(element, "<limit> lower (" + format(limit.lower) + ") must be below upper (" + format(limit.upper) + ")");
    }
    if (!(limit.velocity > 0.0)) fail(element, "<limit> velocity must be positive (got " + format(limit.velocity) + ")");
    if (!(limit.effort > 0.0)) fail(element, "<limit> effort must be positive (got " + format(limit.effort) + ")");
    double friction = 0.0, damping = 0.0;
    if (joint.dynamics) {
      friction = joint.dynamics->friction;
      damping = joint.dynamics->damping;
      if (!std::isfinite(friction) || !std::isfinite(damping) || friction < 0.0 || damping < 0.0) {
        fail(element, "<dynamics> friction and damping must be finite and non-negative");
      }
    }
    const auto i = static_cast<Eigen::Index>(model.joint_names.size());
    model.joint_names.push_back(joint.name);
    model.joint_placements.push_back(placement);
    model.joint_axes.push_back(axis.normalized());
    model.position_lower.conservativeResize(i + 1);
    model.position_upper.conservativeResize(i + 1);
    model.velocity_limit.conservativeResize(i + 1);
    model.effort_limit.conservativeResize(i + 1);
    model.coulomb_friction.conservativeResize(i + 1);
    model.viscous_friction.conservativeResize(i + 1);
    model.position_lower[i] = limit.lower;
    model.position_upper[i] = limit.upper;
    model.velocity_limit[i] = limit.velocity;
    model.effort_limit[i] = limit.effort;
    model.coulomb_friction[i] = friction;
    model.viscous_friction[i] = damping;
  }

 private:
  std::string source_;
  double mass_ = 0.0;
  Eigen::Vector3d first_moment_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_origin_ = Eigen::Matrix3d::Zero();
};

const char* jointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& source_name) {
  std::lock_guard<std::mutex> lock(consoleMutex());
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed;
  std::string exception_text;
  try {
    parsed = urdf::parseURDF(xml);
  } catch (const std::exception& error) {
    exception_text = error.what();
  } catch (...) {
    exception_text = "unknown error";
  }
  console_bridge::restorePreviousOutputHandler();
  if (!parsed) {
    std::string reason = !handler.errors.empty() ? handler.errors : exception_text;
    if (reason.empty()) reason = "urdfdom could not parse it";
    throw ModelError(source_name + ": not a valid URDF: " + oneLine(reason));
  }
  return parsed;
}

}  // namespace

Model parseUrdf(const std::string& xml, const std::string& source_name) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) throw ModelError(source_name + ": empty file");
  detail::checkUrdfNumbers(xml, source_name);
  const urdf::ModelInterfaceSharedPtr parsed = parseWithUrdfdom(xml, source_name);
  ModelBuilder builder(source_name);

  Model model;
  model.name = parsed->getName();
  model.source = source_name;
  urdf::LinkConstSharedPtr link = parsed->getRoot();
  if (!link) builder.fail("robot " + quotedText(model.name), "has no root link");
  model.link_names.push_back(link->name);
  model.merged_links.emplace_back();
  model.link_frames.push_back({link->name, 0, Eigen::Isometry3d::Identity()});
  builder.addInertial(*link, Eigen::Isometry3d::Identity(), false);

  // Walk the chain from the root. body_from_link is the pose of the current
  // URDF link in the frame of the body it is merged into.
  Eigen::Isometry3d body_from_link = Eigen::Isometry3d::Identity();
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() > 1) {
      builder.fail("link " + quotedText(link->name), "has " + std::to_string(link->child_joints.size()) +
                                                    " child joints (a branch); only serial chains are supported");
    }
    const urdf::Joint& joint = *link->child_joints.front();
    const std::string element = "joint " + quotedText(joint.name);
    const Eigen::Isometry3d link_from_joint = builder.pose(joint.parent_to_joint_origin_transform, element);
    urdf::LinkConstSharedPtr child = parsed->getLink(joint.child_link_name);
    if (!child) builder.fail(element, "child link " + quotedText(joint.child_link_name) + " not found");
    if (joint.type == urdf::Joint::FIXED) {
      // A fixed joint only moves the frame: the child's inertia joins the
      // current body.
      body_from_link = body_from_link * link_from_joint;
      model.merged_links.back().push_back(child->name);
      model.link_frames.push_back({child->name, static_cast<int>(model.joint_names.size()), body_from_link});
      builder.addInertial(*child, body_from_link, false);
    } else if (joint.type == urdf::Joint::REVOLUTE) {
      builder.addJoint(model, joint, body_from_link * link_from_joint);
      model.inertias.push_back(builder.takeBody());
      body_from_link.setIdentity();
      model.link_names.push_back(child->name);
      model.merged_links.emplace_back();
      model.link_frames.push_back({child->name, static_cast<int>(model.joint_names.size()), body_from_link});
      builder.addInertial(*child, body_from_link, true);
    } else {
      builder.fail(element, std::string("type '") + jointTypeName(joint.type) +
                                "' is not supported (only revolute joints with limits, and fixed joints)");
    }
    link = child;
  }
  model.inertias.push_back(builder.takeBody());
  model.nq = static_cast<int>(model.joint_names.size());
  if (model.nq == 0) builder.fail("robot " + quotedText(model.name), "has no revolute joint");
  model.armature = Eigen::VectorXd::Zero(model.nq);
  // The tool frame is the chain's last link: fixed joints after the last
  // moving one (a flange, a tool) are kept as a fixed transform.
  model.setToolLink(model.link_frames.back().name);
  return model;
}

Model loadUrdf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ModelError("cannot open URDF file " + quotedText(path, 200));
  std::error_code size_error;
  const auto bytes = std::filesystem::file_size(path, size_error);
  if (!size_error && bytes > detail::kMaxUrdfBytes) {
    throw ModelError(path + ": " + std::to_string(bytes) + " bytes, more than the URDF size limit of " +
                     std::to_string(detail::kMaxUrdfBytes) + " bytes");
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parseUrdf(text.str(), path);
}

std::string defaultRobotPath() { return robotsFolderPath() + "/irb120/irb120.urdf"; }

std::string defaultRobotDescriptionPath() { return robotsFolderPath() + "/irb120/irb120.yaml"; }

}  // namespace catchopt
