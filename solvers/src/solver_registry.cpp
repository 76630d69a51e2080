// SolverRegistry: the list of backends and its look-ups (solver_registry.hpp).
#include "catchopt/solvers/solver_registry.hpp"

#include <utility>

#include "catchopt/core/error.hpp"

namespace catchopt {

void SolverRegistry::add(const std::string& summary, SolverFactory factory) {
  const std::unique_ptr<Solver> prototype = factory ? factory() : nullptr;
  if (prototype == nullptr) throw InputError("backend registration: the factory makes no solver");
  const std::string name = prototype->name();
  if (find(name) != nullptr) throw InputError("backend '" + name + "' is registered twice");
  backends_.push_back({name, summary, std::move(factory), prototype->capabilities(), prototype->optionInfo()});
}

std::vector<std::string> SolverRegistry::names() const {
  std::vector<std::string> names;
  for (const BackendEntry& backend : backends_) names.push_back(backend.name);
  return names;
}

const BackendEntry* SolverRegistry::find(const std::string& name) const {
  for (const BackendEntry& backend : backends_) {
    if (backend.name == name) return &backend;
  }
  return nullptr;
}

std::unique_ptr<Solver> SolverRegistry::make(const std::string& name) const {
  if (const BackendEntry* backend = find(name); backend != nullptr) return backend->factory();
  std::string list;
  for (const std::string& known : names()) list += (list.empty() ? "" : ", ") + known;
  throw InputError("unknown solver '" + name + "' (available: " + list + ")");
}

}  // namespace catchopt
