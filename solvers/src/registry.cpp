// The backend registry: which backends this binary was built with.
// Each backend's header is only included where CMake found its folder.

#include <functional>
#include <utility>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/solver.hpp"

#ifdef CATCHOPT_WITH_IPOPT
#include "catchopt/solvers/ipopt_solver.hpp"
#endif
#ifdef CATCHOPT_WITH_NLOPT
#include "catchopt/solvers/nlopt_solver.hpp"
#endif
#ifdef CATCHOPT_WITH_CERES
#include "catchopt/solvers/ceres_solver.hpp"
#endif
#ifdef CATCHOPT_WITH_REACHABILITY
#include "catchopt/solvers/reachability_solver.hpp"
#endif
#ifdef CATCHOPT_WITH_IPM
#include "catchopt/solvers/ipm_solver.hpp"
#endif

namespace catchopt {

namespace {
using Factory = std::function<std::unique_ptr<Solver>()>;

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> factories = {
#ifdef CATCHOPT_WITH_IPOPT
      {"ipopt", [] { return std::make_unique<IpoptSolver>(); }},
#endif
#ifdef CATCHOPT_WITH_NLOPT
      {"nlopt", [] { return std::make_unique<NloptSolver>(); }},
#endif
#ifdef CATCHOPT_WITH_CERES
      {"ceres", [] { return std::make_unique<CeresSolver>(); }},
#endif
#ifdef CATCHOPT_WITH_REACHABILITY
      {"reachability", [] { return std::make_unique<ReachabilitySolver>(); }},
#endif
#ifdef CATCHOPT_WITH_IPM
      {"ipm", [] { return std::make_unique<InteriorPointSolver>(); }},
#endif
  };
  return factories;
}
}  // namespace

std::vector<std::string> availableSolvers() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Solver> makeSolver(const std::string& name) {
  for (const auto& [known, factory] : registry()) {
    if (known == name) return factory();
  }
  std::string list;
  for (const auto& known : availableSolvers()) list += (list.empty() ? "" : ", ") + known;
  throw InputError("unknown solver '" + name + "' (available: " + list + ")");
}

}  // namespace catchopt
