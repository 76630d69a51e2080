// catchopt solvers [--json]: every backend this build registered, with its
// capabilities and every option (type, default, range, doc), as the
// registry (solver_registry.hpp) states them.
#include <iostream>
#include <memory>
#include <sstream>
#include <nlohmann/json.hpp>

#include "catchopt/problems/path_objective.hpp"
#include "catchopt/solvers/solver_registry.hpp"
#include "command.hpp"

namespace catchopt::cli {
namespace {

template <class T>
nlohmann::json namesOf(const std::vector<T>& values) {
  nlohmann::json names = nlohmann::json::array();
  for (const T value : values) names.push_back(std::string(toString(value)));
  return names;
}

nlohmann::json capabilitiesJson(const SolverCapabilities& capabilities) {
  // Empty lists mean "any": written as "any" so a reader need not know the convention.
  const nlohmann::json any = "any";
  return {{"general_objective", capabilities.general_objective},
          {"equality_constraints", capabilities.equality_constraints},
          {"inequality_constraints", capabilities.inequality_constraints},
          {"nonlinear_constraints", capabilities.nonlinear_constraints},
          {"uses_hessian", capabilities.uses_hessian},
          {"uses_residuals", capabilities.uses_residuals},
          {"problem_families", capabilities.problem_families.empty() ? any : namesOf(capabilities.problem_families)},
          {"path_objectives", capabilities.path_objectives.empty() ? any : namesOf(capabilities.path_objectives)}};
}

nlohmann::json backendJson(const BackendEntry& backend) {
  nlohmann::json options = nlohmann::json::array();
  for (const OptionInfo& option : backend.options) {
    options.push_back({{"key", option.key},
                       {"type", std::string(toString(option.type))},
                       {"default", option.default_text},
                       {"range", option.range_text},
                       {"doc", option.doc}});
  }
  return {{"name", backend.name},
          {"summary", backend.summary},
          {"capabilities", capabilitiesJson(backend.capabilities)},
          {"options", options}};
}

// The capabilities as one line: what the backend accepts and what it reads.
std::string capabilitiesLine(const SolverCapabilities& capabilities) {
  std::string line = capabilities.general_objective ? "any smooth objective" : "least-squares objectives";
  if (!capabilities.equality_constraints) line += ", no equality rows";
  if (!capabilities.inequality_constraints) line += ", no inequality rows";
  if (!capabilities.nonlinear_constraints) line += ", linear rows only";
  if (!capabilities.problem_families.empty()) {
    line += "; only " + namesOf(capabilities.problem_families).dump() + " problems";
  }
  if (!capabilities.path_objectives.empty()) {
    line += " with the objective " + namesOf(capabilities.path_objectives).dump();
  }
  if (capabilities.uses_hessian) line += "; uses the Hessian";
  if (capabilities.uses_residuals) line += "; uses the residual form";
  return line;
}

void runSolvers(bool json) {
  const SolverRegistry& registry = solverRegistry();
  if (json) {
    nlohmann::json backends = nlohmann::json::array();
    for (const BackendEntry& backend : registry.backends()) backends.push_back(backendJson(backend));
    std::cout << nlohmann::json{{"solvers", backends}}.dump(2) << "\n";
    return;
  }
  for (const BackendEntry& backend : registry.backends()) {
    std::cout << backend.name << ": " << backend.summary << "\n  accepts: " << capabilitiesLine(backend.capabilities)
              << "\n  options:\n";
    std::istringstream help(optionsHelp(backend.options));
    for (std::string line; std::getline(help, line);) std::cout << "    " << line << "\n";
    std::cout << "\n";
  }
}

void setupSolvers(CLI::App& app) {
  CLI::App* command = app.add_subcommand("solvers", "List the backends built, their capabilities and options");
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "print JSON instead of text");
  command->callback([json] { runSolvers(*json); });
}

const CommandRegistrar registrar(25, &setupSolvers);

}  // namespace
}  // namespace catchopt::cli
