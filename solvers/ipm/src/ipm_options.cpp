// InteriorPointSolver::Options: validation and the text form used by setOption().
#include <cmath>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/ipm_solver.hpp"
#include "catchopt/solvers/option_text.hpp"

namespace catchopt {

namespace {
bool positive(double value) { return std::isfinite(value) && value > 0.0; }
}  // namespace

bool InteriorPointSolver::Options::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (!positive(tolerance)) return fail("tol must be > 0");
  if (!positive(constraint_violation_tolerance)) return fail("constr_viol_tol must be > 0");
  if (max_iterations < 0) return fail("max_iter must be >= 0");
  if (!positive(max_cpu_time_s)) return fail("max_cpu_time must be > 0");
  if (!positive(mu_init)) return fail("mu_init must be > 0");
  if (!positive(bound_push) || bound_push >= 0.5) return fail("bound_push must be in (0, 0.5)");
  if (!positive(warm_start_bound_push)) return fail("warm_start_bound_push must be > 0");
  if (!positive(warm_start_mu_init)) return fail("warm_start_mu_init must be > 0");
  return true;
}

void InteriorPointSolver::setOption(const std::string& key, const std::string& value) {
  Options next = options_;
  if (key == "tol") {
    next.tolerance = parseOptionDouble("ipm", key, value);
  } else if (key == "constr_viol_tol") {
    next.constraint_violation_tolerance = parseOptionDouble("ipm", key, value);
  } else if (key == "max_iter") {
    next.max_iterations = parseOptionInt("ipm", key, value);
  } else if (key == "max_cpu_time") {
    next.max_cpu_time_s = parseOptionDouble("ipm", key, value);
  } else if (key == "mu_init") {
    next.mu_init = parseOptionDouble("ipm", key, value);
  } else if (key == "bound_push") {
    next.bound_push = parseOptionDouble("ipm", key, value);
  } else if (key == "nlp_scaling") {
    next.nlp_scaling = parseOptionBool("ipm", key, value);
  } else if (key == "warm_start") {
    next.warm_start = parseOptionBool("ipm", key, value);
  } else if (key == "warm_start_bound_push") {
    next.warm_start_bound_push = parseOptionDouble("ipm", key, value);
  } else if (key == "warm_start_mu_init") {
    next.warm_start_mu_init = parseOptionDouble("ipm", key, value);
  } else {
    std::string known;
    for (const auto& [name, current] : options()) known += (known.empty() ? "" : ", ") + name;
    throw InputError("unknown ipm option '" + key + "' (known: " + known + ")");
  }
  std::string error;
  if (!next.IsValid(&error)) throw InputError("ipm option " + key + " = '" + value + "': " + error);
  options_ = next;
}

std::map<std::string, std::string> InteriorPointSolver::options() const {
  return {
      {"tol", optionText(options_.tolerance)},
      {"constr_viol_tol", optionText(options_.constraint_violation_tolerance)},
      {"max_iter", std::to_string(options_.max_iterations)},
      {"max_cpu_time", optionText(options_.max_cpu_time_s)},
      {"mu_init", optionText(options_.mu_init)},
      {"bound_push", optionText(options_.bound_push)},
      {"nlp_scaling", options_.nlp_scaling ? "true" : "false"},
      {"warm_start", options_.warm_start ? "true" : "false"},
      {"warm_start_bound_push", optionText(options_.warm_start_bound_push)},
      {"warm_start_mu_init", optionText(options_.warm_start_mu_init)},
  };
}

}  // namespace catchopt
