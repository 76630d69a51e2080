// NloptSolver::Options: validation, text options and capabilities.

#include <array>
#include <cmath>
#include <sstream>
#include <string_view>

#include "catchopt/core/error.hpp"
#include "catchopt/solvers/option_text.hpp"
#include "catchopt/solvers/nlopt_solver.hpp"

namespace catchopt {

namespace {

// Text parsing shared by every backend (option_text.hpp), named for this one.
double parseDouble(const std::string& key, const std::string& value) { return parseOptionDouble("nlopt", key, value); }
int parseInt(const std::string& key, const std::string& value) { return parseOptionInt("nlopt", key, value); }
[[maybe_unused]] bool parseBool(const std::string& key, const std::string& value) {
  return parseOptionBool("nlopt", key, value);
}
std::string text(double value) { return optionText(value); }

std::string badValue(const std::string& key, const std::string& value, const std::string& why) {
  return "nlopt option '" + key + "': bad value '" + value + "' (" + why + ")";
}

constexpr std::array<std::string_view, 5> kAlgorithms = {"slsqp", "auglag", "auglag_eq", "mma", "ccsaq"};
constexpr std::array<std::string_view, 4> kLocalAlgorithms = {"lbfgs", "slsqp", "mma", "ccsaq"};

template <std::size_t K>
bool isOneOf(const std::string& name, const std::array<std::string_view, K>& names) {
  for (const auto& known : names) {
    if (name == known) return true;
  }
  return false;
}

template <std::size_t K>
std::string listOf(const std::array<std::string_view, K>& names) {
  std::string list;
  for (const auto& known : names) list += (list.empty() ? "" : ", ") + std::string(known);
  return list;
}

}  // namespace

bool NloptSolver::Options::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (!isOneOf(algorithm, kAlgorithms)) {
    return fail("algorithm '" + algorithm + "' is not one of " + listOf(kAlgorithms));
  }
  if (!isOneOf(local_algorithm, kLocalAlgorithms)) {
    return fail("local_algorithm '" + local_algorithm + "' is not one of " + listOf(kLocalAlgorithms));
  }
  if (!(xtol_rel >= 0.0) || !std::isfinite(xtol_rel)) return fail("xtol_rel must be finite and >= 0");
  if (!(ftol_rel >= 0.0) || !std::isfinite(ftol_rel)) return fail("ftol_rel must be finite and >= 0");
  if (!(local_xtol_rel >= 0.0) || !std::isfinite(local_xtol_rel)) return fail("local_xtol_rel must be finite and >= 0");
  if (!(local_ftol_rel >= 0.0) || !std::isfinite(local_ftol_rel)) return fail("local_ftol_rel must be finite and >= 0");
  if (xtol_rel == 0.0 && ftol_rel == 0.0) return fail("xtol_rel and ftol_rel cannot both be 0 (no stopping test)");
  if (!(constraint_tolerance > 0.0) || !std::isfinite(constraint_tolerance)) {
    return fail("constraint_tolerance must be finite and > 0");
  }
  if (max_evaluations <= 0) return fail("max_evaluations must be > 0");
  if (!(max_time_s >= 0.0) || !std::isfinite(max_time_s)) return fail("max_time_s must be finite and >= 0");
  return true;
}

NloptSolver::NloptSolver(const Options& options) { setOptions(options); }

void NloptSolver::setOptions(const Options& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("nlopt options: " + error);
  options_ = options;
}

SolverCapabilities NloptSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.general_objective = true;
  capabilities.nonlinear_constraints = true;
  capabilities.uses_hessian = false;
  capabilities.uses_residuals = false;
  const std::string& algorithm = options_.algorithm;
  // MMA and CCSAQ (Svanberg 2002) are conservative convex approximations of
  // inequality constraints only; NLopt rejects equality constraints for them.
  if (algorithm == "mma" || algorithm == "ccsaq") capabilities.equality_constraints = false;
  // AUGLAG_EQ leaves inequalities to the local algorithm; L-BFGS takes none.
  if (algorithm == "auglag_eq" && options_.local_algorithm == "lbfgs") capabilities.inequality_constraints = false;
  return capabilities;
}

void NloptSolver::setOption(const std::string& key, const std::string& value) {
  Options changed = options_;
  if (key == "algorithm") {
    changed.algorithm = value;
  } else if (key == "local_algorithm") {
    changed.local_algorithm = value;
  } else if (key == "xtol_rel") {
    changed.xtol_rel = parseDouble(key, value);
  } else if (key == "ftol_rel") {
    changed.ftol_rel = parseDouble(key, value);
  } else if (key == "local_xtol_rel") {
    changed.local_xtol_rel = parseDouble(key, value);
  } else if (key == "local_ftol_rel") {
    changed.local_ftol_rel = parseDouble(key, value);
  } else if (key == "constraint_tolerance") {
    changed.constraint_tolerance = parseDouble(key, value);
  } else if (key == "max_evaluations") {
    changed.max_evaluations = parseInt(key, value);
  } else if (key == "max_time_s") {
    changed.max_time_s = parseDouble(key, value);
  } else {
    throw InputError("unknown nlopt option '" + key +
                     "' (known: algorithm, local_algorithm, xtol_rel, ftol_rel, local_xtol_rel, local_ftol_rel, "
                     "constraint_tolerance, "
                     "max_evaluations, max_time_s)");
  }
  std::string error;
  if (!changed.IsValid(&error)) throw InputError(badValue(key, value, error));
  options_ = changed;
}

std::map<std::string, std::string> NloptSolver::options() const {
  return {{"algorithm", options_.algorithm},
          {"local_algorithm", options_.local_algorithm},
          {"xtol_rel", text(options_.xtol_rel)},
          {"ftol_rel", text(options_.ftol_rel)},
          {"local_xtol_rel", text(options_.local_xtol_rel)},
          {"local_ftol_rel", text(options_.local_ftol_rel)},
          {"constraint_tolerance", text(options_.constraint_tolerance)},
          {"max_evaluations", std::to_string(options_.max_evaluations)},
          {"max_time_s", text(options_.max_time_s)}};
}

}  // namespace catchopt
