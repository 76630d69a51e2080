// PathParameterBuilder's evaluation of the path dynamics: the fused
// recursion on the distinct points against the three-pass evaluation of
// every set (midpoints, grid points, dense samples), and the dense samples
// that are grid points and midpoints.
#include <gtest/gtest.h>

#include "catchopt/problems/path_parameter_builder.hpp"
#include "catchopt/test_support/irb120_reference.hpp"

namespace catchopt {
namespace {

// Largest entry of |a - b| relative to max(1, |b|).
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.size() == 0 || a.rows() != b.rows() || a.cols() != b.cols()) return a.size() == b.size() ? 0.0 : 1.0;
  return ((a - b).array().abs() / b.array().abs().max(1.0)).maxCoeff();
}

TEST(PathParameterBuilder, FusedEvaluationEqualsTheThreePassEvaluationOfEverySet) {
  testing::Irb120Reference reference;
  const CubicPath path = reference.path(0.5);
  for (const Discretization discretization : {Discretization::kMidpoint, Discretization::kSafe}) {
    for (const int dense_samples : {0, 4, 5, 10}) {
      if (discretization == Discretization::kSafe && dense_samples < 4) continue;
      SCOPED_TRACE(std::string(toString(discretization)) + ", dense_samples " + std::to_string(dense_samples));
      PathParameterSettings settings;  // the default problem: speed limits, viscous friction
      settings.num_points = 23;
      settings.s_begin = 0.13;
      settings.b_init = 1.0;
      settings.discretization = discretization;
      settings.dense_samples = dense_samples;
      PathParameterBuilder fused, three_pass(PathDynamicsEvaluation::kThreePassEverySet);
      const PathParameterData& ours = fused.build(reference.model, reference.data, path, settings);
      const PathParameterData& theirs = three_pass.build(reference.model, reference.data, path, settings);
      for (const auto member : {&PathParameterData::m_mid, &PathParameterData::c_mid, &PathParameterData::g_mid,
                                &PathParameterData::m_grid, &PathParameterData::c_grid, &PathParameterData::g_grid,
                                &PathParameterData::m_dense, &PathParameterData::c_dense,
                                &PathParameterData::g_dense, &PathParameterData::fv_mid, &PathParameterData::fv_grid,
                                &PathParameterData::fv_dense}) {
        EXPECT_LT(relativeDifference(ours.*member, theirs.*member), 1e-12);
      }
      EXPECT_EQ(ours.dq_mid, theirs.dq_mid);
      EXPECT_EQ(ours.ddq_grid, theirs.ddq_grid);
      // The curvature bounds are second differences of step ds / S: round-off
      // of 1e-14 in the samples moves them by 1e-14 / (ds / S)^2 at most.
      for (const auto member : {&PathParameterData::torque_curvature_a, &PathParameterData::torque_curvature_b,
                                &PathParameterData::torque_curvature_g, &PathParameterData::torque_jump}) {
        EXPECT_LT(relativeDifference(ours.*member, theirs.*member), 1e-6);
      }
      if (dense_samples > 0) {
        // Grid points and (even S) midpoints are dense columns, to the bit.
        for (int i = 0; i < settings.num_points; ++i) {
          EXPECT_EQ(ours.m_grid.col(i), ours.m_dense.col(i * dense_samples));
          EXPECT_EQ(ours.g_grid.col(i), ours.g_dense.col(i * dense_samples));
        }
        if (dense_samples % 2 == 0) {
          for (int i = 0; i + 1 < settings.num_points; ++i) {
            EXPECT_EQ(ours.c_mid.col(i), ours.c_dense.col(i * dense_samples + dense_samples / 2));
          }
        }
      }
    }
  }
}

TEST(PathParameterBuilder, MidpointsAndGridPointsAreWhereTheGridSaysWithFusedEvaluation) {
  testing::Irb120Reference reference;
  const CubicPath path = reference.path(0.5);
  PathParameterSettings settings;
  settings.num_points = 11;
  settings.s_begin = 0.2;
  PathParameterBuilder builder;
  const PathParameterData& data = builder.build(reference.model, reference.data, path, settings);
  PathDynamicsCoefficients at;
  for (int i = 0; i + 1 < data.num_points; ++i) {
    computePathDynamics(reference.model, reference.data, path, Eigen::VectorXd::Constant(1, data.gridPoint(i)), at);
    EXPECT_EQ(data.m_grid.col(i), at.m.col(0));
    computePathDynamics(reference.model, reference.data, path,
                        Eigen::VectorXd::Constant(1, data.gridPoint(i) + 0.5 * data.ds), at);
    EXPECT_EQ(data.m_mid.col(i), at.m.col(0));
    EXPECT_EQ(data.c_mid.col(i), at.c.col(0));
  }
}

}  // namespace
}  // namespace catchopt
