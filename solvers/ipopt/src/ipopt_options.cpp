// IpoptSolver::Options: validation and the text form used by setOption().
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/option_text.hpp"
#include "catchopt/solvers/ipopt_solver.hpp"

namespace catchopt {

namespace {

// Text parsing shared by every backend (option_text.hpp), named for this one.
double parseDouble(const std::string& key, const std::string& value) { return parseOptionDouble("ipopt", key, value); }
int parseInt(const std::string& key, const std::string& value) { return parseOptionInt("ipopt", key, value); }
[[maybe_unused]] bool parseBool(const std::string& key, const std::string& value) {
  return parseOptionBool("ipopt", key, value);
}
std::string text(double value) { return optionText(value); }

bool oneOf(const std::string& value, const std::vector<std::string>& allowed) {
  return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

bool IpoptSolver::Options::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (!positive(tolerance)) return fail("tol must be > 0");
  if (!positive(acceptable_tolerance)) return fail("acceptable_tol must be > 0");
  if (!positive(constraint_violation_tolerance)) return fail("constr_viol_tol must be > 0");
  if (max_iterations < 0) return fail("max_iter must be >= 0");
  if (!positive(max_cpu_time_s)) return fail("max_cpu_time must be > 0");
  if (!oneOf(linear_solver, {"mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso", "wsmp"})) {
    return fail("linear_solver must be mumps, ma27, ma57, ma77, ma86, ma97, pardiso or wsmp");
  }
  if (print_level < 0 || print_level > 12) return fail("print_level must be in 0..12");
  if (!oneOf(mu_strategy, {"monotone", "adaptive"})) return fail("mu_strategy must be monotone or adaptive");
  if (!oneOf(hessian_approximation, {"exact", "limited-memory"})) {
    return fail("hessian_approximation must be exact or limited-memory");
  }
  if (!oneOf(fixed_variable_treatment, {"make_parameter", "make_constraint", "relax_bounds"})) {
    return fail("fixed_variable_treatment must be make_parameter, make_constraint or relax_bounds");
  }
  if (!oneOf(nlp_scaling_method, {"gradient-based", "none"})) {
    return fail("nlp_scaling_method must be gradient-based or none");
  }
  if (!positive(warm_start_bound_push)) return fail("warm_start_bound_push must be > 0");
  if (!positive(warm_start_mu_init)) return fail("warm_start_mu_init must be > 0");
  return true;
}

void IpoptSolver::setOption(const std::string& key, const std::string& value) {
  Options next = options_;
  if (key == "tol") {
    next.tolerance = parseDouble(key, value);
  } else if (key == "acceptable_tol") {
    next.acceptable_tolerance = parseDouble(key, value);
  } else if (key == "constr_viol_tol") {
    next.constraint_violation_tolerance = parseDouble(key, value);
  } else if (key == "max_iter") {
    next.max_iterations = parseInt(key, value);
  } else if (key == "max_cpu_time") {
    next.max_cpu_time_s = parseDouble(key, value);
  } else if (key == "linear_solver") {
    next.linear_solver = value;
  } else if (key == "print_level") {
    next.print_level = parseInt(key, value);
  } else if (key == "mu_strategy") {
    next.mu_strategy = value;
  } else if (key == "hessian_approximation") {
    next.hessian_approximation = value;
  } else if (key == "fixed_variable_treatment") {
    next.fixed_variable_treatment = value;
  } else if (key == "nlp_scaling_method") {
    next.nlp_scaling_method = value;
  } else if (key == "warm_start") {
    next.warm_start = parseBool(key, value);
  } else if (key == "warm_start_bound_push") {
    next.warm_start_bound_push = parseDouble(key, value);
  } else if (key == "warm_start_mu_init") {
    next.warm_start_mu_init = parseDouble(key, value);
  } else {
    std::string known;
    for (const auto& [name, current] : options()) known += (known.empty() ? "" : ", ") + name;
    throw InputError("unknown ipopt option '" + key + "' (known: " + known + ")");
  }
  std::string error;
  if (!next.IsValid(&error)) throw InputError("ipopt option " + key + " = '" + value + "': " + error);
  options_ = next;
}

std::map<std::string, std::string> IpoptSolver::options() const {
  return {
      {"tol", text(options_.tolerance)},
      {"acceptable_tol", text(options_.acceptable_tolerance)},
      {"constr_viol_tol", text(options_.constraint_violation_tolerance)},
      {"max_iter", std::to_string(options_.max_iterations)},
      {"max_cpu_time", text(options_.max_cpu_time_s)},
      {"linear_solver", options_.linear_solver},
      {"print_level", std::to_string(options_.print_level)},
      {"mu_strategy", options_.mu_strategy},
      {"hessian_approximation", options_.hessian_approximation},
      {"fixed_variable_treatment", options_.fixed_variable_treatment},
      {"nlp_scaling_method", options_.nlp_scaling_method},
      {"warm_start", options_.warm_start ? "true" : "false"},
      {"warm_start_bound_push", text(options_.warm_start_bound_push)},
      {"warm_start_mu_init", text(options_.warm_start_mu_init)},
  };
}

}  // namespace catchopt
