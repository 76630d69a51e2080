#include "catchopt/core/geometric_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace catchopt {

namespace {
// Grid arithmetic (s_begin + i ds) can overshoot 1 by a few ulps.
constexpr double kParameterTolerance = 1e-12;
}  // namespace

void GeometricPath::evaluate(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                             Eigen::Ref<Eigen::VectorXd> ddq) const {
  const int n = dof();
  if (q.size() != n || dq.size() != n || ddq.size() != n) {
    throw std::invalid_argument("GeometricPath::evaluate: outputs must have dim " + std::to_string(n));
  }
  if (!std::isfinite(s) || s < -kParameterTolerance || s > 1.0 + kParameterTolerance) {
    throw std::invalid_argument("GeometricPath::evaluate: s = " + std::to_string(s) + " is outside [0, 1]");
  }
  evaluateImpl(std::clamp(s, 0.0, 1.0), q, dq, ddq);
}

}  // namespace catchopt
