// The dynamics algorithms do not allocate once Data exists. Every heap
// allocation is counted for this test program only: Eigen allocates through
// std::malloc (not operator new), so malloc itself is counted, by replacing
// it (forwarding to glibc's __libc_malloc) or, under AddressSanitizer, whose
// malloc must stay in place, through the sanitizer's allocation hooks.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>

#include "catchopt/core/dynamics.hpp"
#include "catchopt/core/path/cubic_path.hpp"
#include "catchopt/core/path_dynamics.hpp"
#include "catchopt/test_support/robot_fixtures.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Declared here (from sanitizer/allocator_interface.h, not always installed).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void countAllocation(const volatile void*, std::size_t) { ++g_allocations; }
void ignoreFree(const volatile void*) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* realloc(void* pointer, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(pointer, size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
}
#endif

namespace catchopt {
namespace {

TEST(NoAllocation, AlgorithmsDoNotAllocateOnceDataExists) {
  const Model& model = test::irb120();
  Data data(model);
  std::mt19937 rng(30);
  const auto [q, qd, qdd] = test::randomState(model, rng, 2.0, 5.0);
  Eigen::MatrixXd J(6, model.nq);
  const CubicPath path(q, test::randomConfiguration(model, rng), qd, Eigen::VectorXd::Zero(model.nq));
  const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(50, 0.0, 1.0);
  PathDynamicsCoefficients coefficients;
  coefficients.resize(model.nq, 50);

  const long before = g_allocations.load();
  double energy = 0.0;
  forwardKinematics(model, data, q);
  computeJacobian(model, data, q, model.nq, J);
  rnea(model, data, q, qd, qdd);
  rneaNoGravity(model, data, q, qd, qdd);
  crba(model, data, q);
  computeGravity(model, data, q);
  computeCoriolisMatrix(model, data, q, qd);
  computeFriction(model, data, qd);
  forwardDynamics(model, data, q, qd, qdd);
  energy += kineticEnergy(model, data, q, qd);
  energy += potentialEnergy(model, data, q);
  computePathDynamics(model, data, path, grid, coefficients);
  const long after = g_allocations.load();

  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(energy));
  // The counter works: an Eigen temporary of dynamic size allocates, and so
  // does operator new.
  const long probe = g_allocations.load();
  const Eigen::VectorXd copy = data.M * qd;
  EXPECT_GT(g_allocations.load(), probe);
  EXPECT_TRUE(copy.allFinite());
  const long probe_new = g_allocations.load();
  const auto boxed = std::make_unique<double>(1.0);
  EXPECT_GT(g_allocations.load(), probe_new);
  EXPECT_EQ(*boxed, 1.0);
}

}  // namespace
}  // namespace catchopt
