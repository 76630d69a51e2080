#include "catchopt/core/path/sampled_path.hpp"

#include <string>

#include "catchopt/core/error.hpp"

namespace catchopt {

namespace {
const Eigen::VectorXd& checkedCount(const Eigen::VectorXd& s) {
  if (s.size() < 4) throw InputError("samples: need at least 4 samples, got " + std::to_string(s.size()));
  return s;
}
}  // namespace

SampledPath::SampledPath(const Eigen::VectorXd& s, const Eigen::MatrixXd& q)
    : KnotSplinePath(checkedCount(s), q, SplineEnd::notAKnot(), SplineEnd::notAKnot()) {}

}  // namespace catchopt
