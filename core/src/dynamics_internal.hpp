#pragma once
// Pieces of the dynamics shared by dynamics.cpp and path_dynamics.cpp that
// assume forwardKinematics has already run for the current q.

#include "catchopt/core/model.hpp"

namespace catchopt::detail {

/// Spatial kinematics and world-frame inertias for q (fills data.placements,
/// data.axes, data.inertias). q: dim nq, already checked.
void updateKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// RNEA for the q of the last updateKinematics: out = M qdd + C qd (+ G if
/// with_gravity). qd, qdd, out: dim nq, already checked; out may not alias qd or qdd.
void rneaAfterKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& qd,
                         const Eigen::Ref<const Eigen::VectorXd>& qdd, bool with_gravity,
                         Eigen::Ref<Eigen::VectorXd> out);

/// Throws std::invalid_argument naming the function and argument if size != expected.
void checkSize(const char* function, const char* argument, Eigen::Index size, Eigen::Index expected);

}  // namespace catchopt::detail
