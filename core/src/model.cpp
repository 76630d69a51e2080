#include "catchopt/core/model.hpp"

#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt {

double Model::movingMass() const {
  double total = 0.0;
  for (std::size_t i = 1; i < inertias.size(); ++i) total += inertias[i].mass;
  return total;
}

int Model::linkIndex(const std::string& link_name) const {
  for (std::size_t i = 0; i < link_names.size(); ++i) {
    if (link_names[i] == link_name) return static_cast<int>(i);
    for (const auto& merged : merged_links.at(i)) {
      if (merged == link_name) return static_cast<int>(i);
    }
  }
  throw InputError("robot " + quotedText(name) + " has no link " + quotedText(link_name));
}

void Model::setToolLink(const std::string& link_name) {
  for (const LinkFrame& frame : link_frames) {
    if (frame.name != link_name) continue;
    tool_link = frame.name;
    tool_body = frame.body;
    tool_placement = frame.placement;
    return;
  }
  std::string names;
  for (const LinkFrame& frame : link_frames) names += (names.empty() ? "" : ", ") + frame.name;
  throw InputError("robot " + quotedText(name) + " has no link " + quotedText(link_name) + " on its chain (links: " + names + ")");
}

Data::Data(const Model& model)
    : tau(Eigen::VectorXd::Zero(model.nq)),
      g(Eigen::VectorXd::Zero(model.nq)),
      friction(Eigen::VectorXd::Zero(model.nq)),
      qdd(Eigen::VectorXd::Zero(model.nq)),
      M(Eigen::MatrixXd::Zero(model.nq, model.nq)),
      C(Eigen::MatrixXd::Zero(model.nq, model.nq)),
      placements(static_cast<std::size_t>(model.nq + 1), Eigen::Isometry3d::Identity()),
      axes(static_cast<std::size_t>(model.nq + 1), Vector6d::Zero()),
      axes_rate(static_cast<std::size_t>(model.nq + 1), Vector6d::Zero()),
      velocities(static_cast<std::size_t>(model.nq + 1), Vector6d::Zero()),
      accelerations(static_cast<std::size_t>(model.nq + 1), Vector6d::Zero()),
      forces(static_cast<std::size_t>(model.nq + 1), Vector6d::Zero()),
      inertias(static_cast<std::size_t>(model.nq + 1), Matrix6d::Zero()),
      composite(static_cast<std::size_t>(model.nq + 1), Matrix6d::Zero()),
      composite_gyro(static_cast<std::size_t>(model.nq + 1), Matrix6d::Zero()),
      zero(Eigen::VectorXd::Zero(model.nq)),
      work(Eigen::VectorXd::Zero(model.nq)),
      work2(Eigen::VectorXd::Zero(model.nq)),
      work3(Eigen::VectorXd::Zero(model.nq)),
      work_matrix(Eigen::MatrixXd::Zero(model.nq, model.nq)),
      llt(model.nq) {
  // LLT(n) only reserves; factor an identity once so that its storage is sized.
  llt.compute(Eigen::MatrixXd::Identity(model.nq, model.nq));
}

}  // namespace catchopt
