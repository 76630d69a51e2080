// CeresSolver::Options: validation, text options and capabilities.

#include <cmath>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/option_text.hpp"
#include "catchopt/solvers/ceres_solver.hpp"

namespace catchopt {

namespace {

// Text parsing shared by every backend (option_text.hpp), named for this one.
double parseDouble(const std::string& key, const std::string& value) { return parseOptionDouble("ceres", key, value); }
int parseInt(const std::string& key, const std::string& value) { return parseOptionInt("ceres", key, value); }
[[maybe_unused]] bool parseBool(const std::string& key, const std::string& value) {
  return parseOptionBool("ceres", key, value);
}
std::string text(double value) { return optionText(value); }

std::string badValue(const std::string& key, const std::string& value, const std::string& why) {
  return "ceres option '" + key + "': bad value '" + value + "' (" + why + ")";
}

bool positiveFinite(double value) { return value > 0.0 && std::isfinite(value); }

}  // namespace

bool CeresSolver::Options::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (linear_solver != "sparse_normal_cholesky" && linear_solver != "dense_normal_cholesky" &&
      linear_solver != "dense_qr") {
    return fail("linear_solver '" + linear_solver + "' is not one of sparse_normal_cholesky, dense_normal_cholesky, dense_qr");
  }
  if (max_inner_iterations <= 0) return fail("max_inner_iterations must be > 0");
  if (!(function_tolerance >= 0.0) || !std::isfinite(function_tolerance)) return fail("function_tolerance must be >= 0");
  if (!(gradient_tolerance >= 0.0) || !std::isfinite(gradient_tolerance)) return fail("gradient_tolerance must be >= 0");
  if (!(parameter_tolerance >= 0.0) || !std::isfinite(parameter_tolerance)) {
    return fail("parameter_tolerance must be >= 0");
  }
  if (!positiveFinite(initial_penalty)) return fail("initial_penalty must be finite and > 0");
  if (!(penalty_growth > 1.0) || !std::isfinite(penalty_growth)) return fail("penalty_growth must be finite and > 1");
  if (!positiveFinite(max_penalty) || max_penalty < initial_penalty) {
    return fail("max_penalty must be finite and >= initial_penalty");
  }
  if (!(required_decrease > 0.0 && required_decrease < 1.0)) return fail("required_decrease must be in (0, 1)");
  if (max_outer_iterations <= 0) return fail("max_outer_iterations must be > 0");
  if (!positiveFinite(constraint_tolerance)) return fail("constraint_tolerance must be finite and > 0");
  if (!positiveFinite(optimality_tolerance)) return fail("optimality_tolerance must be finite and > 0");
  if (num_threads <= 0) return fail("num_threads must be > 0");
  return true;
}

CeresSolver::CeresSolver(const Options& options) { setOptions(options); }

void CeresSolver::setOptions(const Options& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("ceres options: " + error);
  options_ = options;
}

SolverCapabilities CeresSolver::capabilities() const {
  SolverCapabilities capabilities;
  // Ceres is a least-squares solver: a general f has no residual form.
  capabilities.general_objective = false;
  capabilities.equality_constraints = true;
  capabilities.inequality_constraints = true;
  capabilities.nonlinear_constraints = true;
  capabilities.uses_hessian = false;
  capabilities.uses_residuals = true;
  return capabilities;
}

void CeresSolver::setOption(const std::string& key, const std::string& value) {
  Options changed = options_;
  if (key == "linear_solver") {
    changed.linear_solver = value;
  } else if (key == "max_inner_iterations") {
    changed.max_inner_iterations = parseInt(key, value);
  } else if (key == "function_tolerance") {
    changed.function_tolerance = parseDouble(key, value);
  } else if (key == "gradient_tolerance") {
    changed.gradient_tolerance = parseDouble(key, value);
  } else if (key == "parameter_tolerance") {
    changed.parameter_tolerance = parseDouble(key, value);
  } else if (key == "initial_penalty") {
    changed.initial_penalty = parseDouble(key, value);
  } else if (key == "penalty_growth") {
    changed.penalty_growth = parseDouble(key, value);
  } else if (key == "max_penalty") {
    changed.max_penalty = parseDouble(key, value);
  } else if (key == "required_decrease") {
    changed.required_decrease = parseDouble(key, value);
  } else if (key == "max_outer_iterations") {
    changed.max_outer_iterations = parseInt(key, value);
  } else if (key == "constraint_tolerance") {
    changed.constraint_tolerance = parseDouble(key, value);
  } else if (key == "optimality_tolerance") {
    changed.optimality_tolerance = parseDouble(key, value);
  } else if (key == "num_threads") {
    changed.num_threads = parseInt(key, value);
  } else {
    throw InputError("unknown ceres option '" + key +
                     "' (known: linear_solver, max_inner_iterations, function_tolerance, gradient_tolerance, "
                     "parameter_tolerance, initial_penalty, penalty_growth, max_penalty, required_decrease, "
                     "max_outer_iterations, constraint_tolerance, optimality_tolerance, num_threads)");
  }
  std::string error;
  if (!changed.IsValid(&error)) throw InputError(badValue(key, value, error));
  options_ = changed;
}

std::map<std::string, std::string> CeresSolver::options() const {
  return {{"linear_solver", options_.linear_solver},
          {"max_inner_iterations", std::to_string(options_.max_inner_iterations)},
          {"function_tolerance", text(options_.function_tolerance)},
          {"gradient_tolerance", text(options_.gradient_tolerance)},
          {"parameter_tolerance", text(options_.parameter_tolerance)},
          {"initial_penalty", text(options_.initial_penalty)},
          {"penalty_growth", text(options_.penalty_growth)},
          {"max_penalty", text(options_.max_penalty)},
          {"required_decrease", text(options_.required_decrease)},
          {"max_outer_iterations", std::to_string(options_.max_outer_iterations)},
          {"constraint_tolerance", text(options_.constraint_tolerance)},
          {"optimality_tolerance", text(options_.optimality_tolerance)},
          {"num_threads", std::to_string(options_.num_threads)}};
}

}  // namespace catchopt
