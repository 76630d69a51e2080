// InteriorPointSolver::Options: validation and the text form used by setOption().
#include <cmath>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/ipm_solver.hpp"

namespace catchopt {

namespace {
bool positive(double value) { return std::isfinite(value) && value > 0.0; }

std::string text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

double parseDouble(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double parsed = 0.0;
  try {
    parsed = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(parsed)) {
    throw InputError("ipm option " + key + ": expected a finite number, got '" + value + "'");
  }
  return parsed;
}

int parseInt(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  long parsed = 0;
  try {
    parsed = std::stol(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || parsed < -2147483647L || parsed > 2147483647L) {
    throw InputError("ipm option " + key + ": expected an integer, got '" + value + "'");
  }
  return static_cast<int>(parsed);
}

bool parseBool(const std::string& key, const std::string& value) {
  if (value == "true" || value == "yes" || value == "1") return true;
  if (value == "false" || value == "no" || value == "0") return false;
  throw InputError("ipm option " + key + ": expected true or false, got '" + value + "'");
}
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
    next.tolerance = parseDouble(key, value);
  } else if (key == "constr_viol_tol") {
    next.constraint_violation_tolerance = parseDouble(key, value);
  } else if (key == "max_iter") {
    next.max_iterations = parseInt(key, value);
  } else if (key == "max_cpu_time") {
    next.max_cpu_time_s = parseDouble(key, value);
  } else if (key == "mu_init") {
    next.mu_init = parseDouble(key, value);
  } else if (key == "bound_push") {
    next.bound_push = parseDouble(key, value);
  } else if (key == "nlp_scaling") {
    next.nlp_scaling = parseBool(key, value);
  } else if (key == "warm_start") {
    next.warm_start = parseBool(key, value);
  } else if (key == "warm_start_bound_push") {
    next.warm_start_bound_push = parseDouble(key, value);
  } else if (key == "warm_start_mu_init") {
    next.warm_start_mu_init = parseDouble(key, value);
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
      {"tol", text(options_.tolerance)},
      {"constr_viol_tol", text(options_.constraint_violation_tolerance)},
      {"max_iter", std::to_string(options_.max_iterations)},
      {"max_cpu_time", text(options_.max_cpu_time_s)},
      {"mu_init", text(options_.mu_init)},
      {"bound_push", text(options_.bound_push)},
      {"nlp_scaling", options_.nlp_scaling ? "true" : "false"},
      {"warm_start", options_.warm_start ? "true" : "false"},
      {"warm_start_bound_push", text(options_.warm_start_bound_push)},
      {"warm_start_mu_init", text(options_.warm_start_mu_init)},
  };
}

}  // namespace catchopt
