// Linear bounds of the viscous term (viscous_friction.hpp).
#include "catchopt/problems/viscous_friction.hpp"

#include <algorithm>
#include <cmath>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt {

ViscousBound viscousBound(double f, bool upper, double x_ref, double x_hi) {
  // x_hi >= kInfinity: no trust region, the second chord is flat
  // (min(x / sqrt(x_r), sqrt(x_r)) <= sqrt(x) for every x >= 0).
  const bool bounded = x_hi < kInfinity;
  x_hi = std::max(x_hi, x_ref);
  const double x_r = std::max(x_ref, kViscousReferenceFloor * (bounded ? std::max(x_hi, 1.0) : 1.0));
  const double root = std::sqrt(x_r);
  ViscousBound bound;
  // Above sqrt for f >= 0 on the upper side, or f < 0 on the lower side: the tangent.
  if ((f >= 0.0) == upper) {
    bound.count = 1;
    bound.pieces[0] = {.offset = f * 0.5 * root, .slope = f * 0.5 / root};
    bound.pieces[1] = bound.pieces[0];
    return bound;
  }
  bound.count = 2;
  bound.pieces[0] = {.offset = 0.0, .slope = f / root};
  const double slope = bounded ? 1.0 / (std::sqrt(std::max(x_hi, x_r)) + root) : 0.0;
  bound.pieces[1] = {.offset = f * (root - slope * x_r), .slope = f * slope};
  return bound;
}

void setViscousReference(PathParameterData& data, const Eigen::Ref<const Eigen::VectorXd>& b_ref) {
  if (!data.hasViscousFriction()) return;
  const int N = data.num_points;
  if (data.viscous_reference.size() != N) data.viscous_reference.resize(N);
  if (data.viscous_trust_upper.size() != N) data.viscous_trust_upper.resize(N);
  data.viscous_reference = b_ref.cwiseMax(0.0);
  data.viscous_reference[0] = data.b_init;
  if (data.b_end) data.viscous_reference[N - 1] = *data.b_end;
  const double floor = std::max(1.0, data.viscous_reference.maxCoeff());
  data.viscous_trust_upper = (kViscousTrustFactor * data.viscous_reference).cwiseMax(floor);
  data.viscous_trust_upper[0] = std::max(data.viscous_trust_upper[0], data.b_init);
}

}  // namespace catchopt
