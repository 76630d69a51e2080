// Sampled derivative bounds of the path-dynamics coefficients (torque_curvature.hpp).
#include "torque_curvature.hpp"

#include <algorithm>
#include <cmath>

namespace catchopt::detail {

namespace {

double signOf(double value) { return value > 0.0 ? 1.0 : (value < 0.0 ? -1.0 : 0.0); }

// Central differences of f (a function of the sample index 0..count-1) of
// step delta at sample p; one-sided at the first and last sample.
template <class F>
double firstDifference(const F& f, int p, int count, double delta) {
  if (p == 0) return (f(1) - f(0)) / delta;
  if (p == count - 1) return (f(p) - f(p - 1)) / delta;
  return (f(p + 1) - f(p - 1)) / (2.0 * delta);
}

template <class F>
double secondDifference(const F& f, int p, int count, double delta) {
  p = std::clamp(p, 1, count - 2);  // the end samples take their neighbour's
  return (f(p + 1) - 2.0 * f(p) + f(p - 1)) / (delta * delta);
}

// kCurvatureSafetyFactor * (max |D| + max |D_{k+1} - D_k|) over the samples
// first..last of the derivative estimate D (the header).
template <class D>
double sampledBound(const D& derivative, int first, int last) {
  double largest = 0.0, step = 0.0;
  double previous = derivative(first);
  largest = std::abs(previous);
  for (int p = first + 1; p <= last; ++p) {
    const double value = derivative(p);
    largest = std::max(largest, std::abs(value));
    step = std::max(step, std::abs(value - previous));
    previous = value;
  }
  return kCurvatureSafetyFactor * (largest + step);
}

}  // namespace

void fillTorqueCurvatureBounds(const PathDynamicsCoefficients& dense, const Eigen::VectorXd& coulomb,
                               PathParameterData& data) {
  const int nq = data.numJoints(), K = data.numIntervals(), S = data.dense_samples;
  const int count = data.numDenseSamples();
  const double delta = data.ds / S;
  for (Eigen::MatrixXd* bound : {&data.torque_curvature_a, &data.torque_curvature_b, &data.torque_curvature_g,
                                 &data.torque_jump}) {
    if (bound->rows() != nq || bound->cols() != K) bound->resize(nq, K);
  }
  for (int j = 0; j < nq; ++j) {
    const double friction = coulomb.size() == nq ? coulomb[j] : 0.0;
    const auto m = [&](int p) { return dense.m(j, p); };
    const auto c = [&](int p) { return dense.c(j, p); };
    // g without its Coulomb step, which is smooth where the path is.
    const auto g = [&](int p) { return dense.g(j, p) - friction * signOf(dense.dq(j, p)); };
    for (int i = 0; i < K; ++i) {
      const int first = i * S, last = first + S;
      const double m2 = sampledBound([&](int p) { return secondDifference(m, p, count, delta); }, first, last);
      const double c1 = sampledBound([&](int p) { return firstDifference(c, p, count, delta); }, first, last);
      const double c2 = sampledBound([&](int p) { return secondDifference(c, p, count, delta); }, first, last);
      const double g2 = sampledBound([&](int p) { return secondDifference(g, p, count, delta); }, first, last);
      data.torque_curvature_a(j, i) = m2 + 4.0 * c1;
      data.torque_curvature_b(j, i) = c2;
      data.torque_curvature_g(j, i) = g2;
      // A sign change of q'_j on the interval moves Fs sgn(q'_j) by up to 2 |Fs|.
      bool changes = false;
      const double sign = signOf(dense.dq(j, first));
      for (int p = first + 1; p <= last && !changes; ++p) changes = signOf(dense.dq(j, p)) != sign;
      data.torque_jump(j, i) = changes ? 2.0 * std::abs(friction) : 0.0;
    }
  }
}

}  // namespace catchopt::detail
