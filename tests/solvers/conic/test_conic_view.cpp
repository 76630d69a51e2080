// The conic view (problems/conic_program.hpp): its optimum is the NLP view's.
#include <gtest/gtest.h>

#include "catchopt/problems/conic_program.hpp"
#include "catchopt/problems/path_parameter_problems.hpp"
#include "catchopt/problems/path_verifier.hpp"
#include "catchopt/solvers/conic_solver.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"
#include "catchopt/test_support/reference_problems.hpp"

namespace catchopt {
namespace {

TEST(ConicView, SmokeEnergy) {
  for (int N : {11, 50}) {
    for (bool safe : {false, true}) {
      for (PathObjective objective : {PathObjective::kTime, PathObjective::kEnergy, PathObjective::kTimeEnergy}) {
        PathParameterSettings settings = testing::torqueOnlySettings();
        if (!safe) settings.discretization = Discretization::kMidpoint;
        const PathParameterData data = testing::referenceData(objective, N, settings);
        auto problem = makePathParameterProblem(data, {objective});
        ConicSolver conic;
        SolveResult ours = conic.solve(*problem);
        const PathVerification v = verifyAndDowngrade(*problem, ours);
        IpoptSolver ipopt;
        ipopt.setOption("tol", "1e-12");
        SolveResult theirs = ipopt.solve(*problem);
        InteriorPointSolver ipm;
        SolveResult third = ipm.solve(*problem);
        if (!ours.isOptimal()) std::printf("  gap %g pres %g dres %g\n", ours.diagnostics["conic.gap"], ours.diagnostics["conic.primal_residual"], ours.diagnostics["conic.dual_residual"]);
        std::printf("N %d safe %d %s: conic %s %d it %.12g (verify %d %s) ipopt %s %.12g ipm %.12g  %.3f ms\n", N, safe,
                    std::string(toString(objective)).c_str(), std::string(toString(ours.status)).c_str(), ours.iterations,
                    ours.objective_value, v.passed, v.failure.c_str(), std::string(toString(theirs.status)).c_str(),
                    theirs.objective_value, third.objective_value, ours.solve_ms);
      }
    }
  }
}

}  // namespace
}  // namespace catchopt
