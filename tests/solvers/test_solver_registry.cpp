// The backend registry and the generic option tables: a backend defined
// here, registered at run time, is seen by everything that lists backends,
// and its table alone gives setOption, options(), IsValid and help.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "catchopt/test_support/small_problems.hpp"

namespace catchopt::testing {
namespace {

/// min 1/2 ||x - p||^2 on the box 0 <= x <= 1, p = (1.5, 0.25, -0.5): the
/// optimum is the clipped p = (1, 0.25, 0), f* = 1/2 (0.25 + 0.25) = 0.25.
class BoxProjection : public SmallProblem {
 public:
  static constexpr double kOptimum = 0.25;
  BoxProjection() : SmallProblem("test/box_projection", 3, 0) {
    for (int i = 0; i < 3; ++i) {
      hessian_.rows.push_back(i);
      hessian_.cols.push_back(i);
    }
  }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override {
    lower.setZero();
    upper.setOnes();
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {}
  void startingPoint(Eigen::Ref<Eigen::VectorXd> x0) const override { x0.setConstant(0.5); }
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const override { return 0.5 * (x - p()).squaredNorm(); }
  void objectiveGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = x - p();
  }
  void constraints(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  void jacobianValues(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const override {}
  void hessianValues(const Eigen::Ref<const Eigen::VectorXd>&, double factor, const Eigen::Ref<const Eigen::VectorXd>&,
                     Eigen::Ref<Eigen::VectorXd> values) const override {
    values.setConstant(factor);
  }

 private:
  static Eigen::Vector3d p() { return {1.5, 0.25, -0.5}; }
};

/// The test-only backend: projected gradient descent, x <- clip(x - step grad f),
/// for bound-constrained problems (no constraint rows).
struct ProjectedGradientOptions {
  /// Step length (the problems here have Hessian I: 1 converges in one step).
  double step = 0.5;
  int max_iterations = 200;
  /// Stop when the projected step is below this (max norm).
  double tolerance = 1e-12;
  /// Only "fixed" (no line search) in this test backend.
  std::string rule = "fixed";
  bool record_history = false;

  static const OptionTable<ProjectedGradientOptions>& table() {
    using O = ProjectedGradientOptions;
    static const OptionTable<O> table("projected_gradient",
                                      {
                                          {"step", &O::step, openInterval(0.0, 2.0), "step length"},
                                          {"max_iter", &O::max_iterations, atLeast(1), "iteration limit"},
                                          {"tol", &O::tolerance, positive(), "projected-step tolerance"},
                                          {"rule", &O::rule, oneOf({"fixed"}), "step rule"},
                                          {"record_history", &O::record_history, anyValue(), "unused"},
                                      },
                                      {{"tol < step", [](const O& o) { return o.tolerance < o.step; }}});
    return table;
  }
  bool IsValid(std::string* error) const { return table().isValid(*this, error); }
};

class ProjectedGradientSolver : public SolverWithOptions<ProjectedGradientOptions> {
 public:
  std::string name() const override { return "projected_gradient"; }
  SolverCapabilities capabilities() const override {
    SolverCapabilities capabilities;
    capabilities.equality_constraints = false;
    capabilities.inequality_constraints = false;
    return capabilities;
  }

 protected:
  SolveResult solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) override {
    const int n = problem.numVariables();
    Eigen::VectorXd lower(n), upper(n), x = x0, gradient(n);
    problem.variableBounds(lower, upper);
    SolveResult result;
    result.status = SolveStatus::kIterationLimit;
    for (result.iterations = 0; result.iterations < options_.max_iterations; ++result.iterations) {
      problem.objectiveGradient(x, gradient);
      const Eigen::VectorXd next = (x - options_.step * gradient).cwiseMax(lower).cwiseMin(upper);
      const double moved = (next - x).lpNorm<Eigen::Infinity>();
      x = next;
      if (moved < options_.tolerance) {
        result.status = SolveStatus::kOptimal;
        break;
      }
    }
    result.x = x;
    return result;
  }
};

// Registered once for the whole test program, as a program would at start-up.
const bool kRegistered = [] {
  solverRegistry().add<ProjectedGradientSolver>("test only: projected gradient on boxes");
  return true;
}();

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(SolverRegistry, BuiltInBackendsAreRegisteredInOrder) {
  const std::vector<std::string> names = availableSolvers();
  const std::vector<std::string> built_in = {"ipopt", "nlopt", "ceres", "reachability", "ipm"};
  ASSERT_GE(names.size(), built_in.size());
  EXPECT_TRUE(std::equal(built_in.begin(), built_in.end(), names.begin()));
  for (const BackendEntry& backend : solverRegistry().backends()) {
    SCOPED_TRACE(backend.name);
    EXPECT_EQ(makeSolver(backend.name)->name(), backend.name);
    EXPECT_FALSE(backend.options.empty());
    EXPECT_FALSE(backend.summary.empty());
  }
}

TEST(SolverRegistry, RunTimeBackendIsListedMadeAndDescribed) {
  ASSERT_TRUE(kRegistered);
  EXPECT_TRUE(contains(availableSolvers(), "projected_gradient"));
  const BackendEntry* entry = solverRegistry().find("projected_gradient");
  ASSERT_NE(entry, nullptr);
  EXPECT_FALSE(entry->capabilities.equality_constraints);
  ASSERT_EQ(entry->options.size(), 5u);
  EXPECT_EQ(entry->options[0].key, "step");
  EXPECT_EQ(entry->options[0].default_text, "0.5");
  EXPECT_EQ(entry->options[0].range_text, "in (0, 2)");
  EXPECT_EQ(entry->options[3].range_text, "one of fixed");
  EXPECT_EQ(optionsHelp(entry->options).substr(0, 47), "step (double, default 0.5, in (0, 2)): step len");

  std::unique_ptr<Solver> solver = makeSolver("projected_gradient");
  solver->setOption("step", "1");
  const SolveResult result = solver->solve(BoxProjection());
  ASSERT_EQ(result.status, SolveStatus::kOptimal) << result.message;
  EXPECT_NEAR(result.objective_value, BoxProjection::kOptimum, 1e-12);
  EXPECT_EQ(result.options.at("step"), "1") << "the result records the options it was solved with";
  EXPECT_THROW(solverRegistry().add<ProjectedGradientSolver>("again"), InputError) << "one name, one backend";
}

TEST(SolverRegistry, ListingFunctionOfTheParameterizedTestsSeesIt) {
  // backendsAccepting() is what tests/solvers instantiates its TEST_P
  // cases from: the run-time backend is there for a problem it takes and
  // absent, by capability, for one it does not.
  EXPECT_TRUE(contains(backendsAccepting(BoxProjection()), "projected_gradient"));
  EXPECT_TRUE(contains(backendsAccepting(BoxProjection()), "ipopt"));
  EXPECT_FALSE(contains(backendsAccepting(Hs071()), "projected_gradient"));
  EXPECT_FALSE(contains(backendsAccepting(Hs071()), "reachability"));
}

TEST(OptionTable, SetParsesChecksRangesAndLeavesOptionsOnError) {
  ProjectedGradientSolver solver;
  solver.setOption("max_iter", "7");
  solver.setOption("record_history", "yes");
  EXPECT_EQ(solver.getOptions().max_iterations, 7);
  EXPECT_TRUE(solver.getOptions().record_history);
  auto message = [&](const std::string& key, const std::string& value) {
    try {
      solver.setOption(key, value);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("step", "2"), "projected_gradient option 'step': bad value '2' (expected in (0, 2))");
  EXPECT_EQ(message("step", "abc"), "projected_gradient option 'step': bad value 'abc' (expected a finite number)");
  EXPECT_EQ(message("max_iter", "1.5"), "projected_gradient option 'max_iter': bad value '1.5' (expected an integer)");
  EXPECT_EQ(message("rule", "armijo"), "projected_gradient option 'rule': bad value 'armijo' (expected one of fixed)");
  EXPECT_EQ(message("tol", "0.7"), "projected_gradient option 'tol': bad value '0.7' (needs tol < step)");
  EXPECT_EQ(message("stp", "1"),
            "unknown projected_gradient option 'stp' (known: step, max_iter, tol, rule, record_history)");
  EXPECT_EQ(solver.getOptions().step, 0.5) << "a refused value changes nothing";
  EXPECT_EQ(solver.getOptions().tolerance, 1e-12);
}

TEST(OptionTable, IsValidNamesTheField) {
  ProjectedGradientOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.max_iterations = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "max_iter must be >= 1 (is 0)");
  options.max_iterations = 1;
  options.step = std::nan("");
  EXPECT_FALSE(options.IsValid(nullptr)) << "a double must be finite";
  EXPECT_THROW(ProjectedGradientSolver().setOptions(options), InputError);
}

TEST(OptionTable, EveryBackendsDefaultsAreValidAndOptionsRoundTrip) {
  for (const BackendEntry& backend : solverRegistry().backends()) {
    SCOPED_TRACE(backend.name);
    const std::unique_ptr<Solver> solver = makeSolver(backend.name);
    const std::map<std::string, std::string> defaults = solver->options();
    ASSERT_EQ(defaults.size(), backend.options.size());
    // Setting every option to its own text changes nothing (results record
    // options() and must read back to the same solver).
    const std::unique_ptr<Solver> copy = makeSolver(backend.name);
    for (const auto& [key, value] : defaults) copy->setOption(key, value);
    EXPECT_EQ(copy->options(), defaults);
    for (const OptionInfo& option : backend.options) {
      EXPECT_TRUE(defaults.count(option.key)) << option.key;
      if (option.type == OptionType::kDouble) {
        EXPECT_EQ(std::stod(option.default_text), std::stod(defaults.at(option.key))) << option.key;
      } else {
        EXPECT_EQ(option.default_text, defaults.at(option.key)) << option.key;
      }
    }
  }
}

}  // namespace
}  // namespace catchopt::testing
