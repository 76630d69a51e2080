// The process's backend registry (solver_registry.hpp), filled with the
// built-in backends by registerBuiltinBackends(), which solvers/CMakeLists.txt
// generates. Part of catchopt::solvers, the one library that links every
// backend; the SolverRegistry class itself is in the solver base, so that
// backends can register without depending on this library.
#include "catchopt/solvers/solver_registry.hpp"

namespace catchopt {

SolverRegistry& solverRegistry() {
  static SolverRegistry registry = [] {
    SolverRegistry built_in;
    registerBuiltinBackends(built_in);
    return built_in;
  }();
  return registry;
}

std::vector<std::string> availableSolvers() { return solverRegistry().names(); }

std::unique_ptr<Solver> makeSolver(const std::string& name) { return solverRegistry().make(name); }

std::vector<std::string> backendsAccepting(const NonlinearProgram& problem) {
  std::vector<std::string> accepting;
  for (const BackendEntry& backend : solverRegistry().backends()) {
    if (unsupportedReason(backend.capabilities, problem).empty()) accepting.push_back(backend.name);
  }
  return accepting;
}

}  // namespace catchopt
