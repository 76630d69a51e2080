#include "catchopt/solvers/reachability_solver.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "catchopt/core/error.hpp"
#include "catchopt/problems/path_parameter_problem.hpp"

namespace catchopt {

namespace {

double parseNumber(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double number = 0.0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(number)) {
    throw InputError("reachability option " + key + ": expected a finite number, got '" + value + "'");
  }
  return number;
}

std::string formatNumber(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

}  // namespace

bool ReachabilitySolver::Options::IsValid(std::string* error) const { return analysis.IsValid(error); }

ReachabilitySolver::ReachabilitySolver(const Options& options) : options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw InputError("reachability options: " + error);
}

SolverCapabilities ReachabilitySolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.problem_prefixes = {"path_parameter/time"};
  return capabilities;
}

void ReachabilitySolver::setOption(const std::string& key, const std::string& value) {
  Options next = options_;
  if (key == "interval_tolerance") {
    next.analysis.interval_tolerance = parseNumber(key, value);
  } else if (key == "zero_coefficient_tolerance") {
    next.analysis.zero_coefficient_tolerance = parseNumber(key, value);
  } else if (key == "require_certificate") {
    if (value == "true") {
      next.require_certificate = true;
    } else if (value == "false") {
      next.require_certificate = false;
    } else {
      throw InputError("reachability option require_certificate: expected true or false, got '" + value + "'");
    }
  } else {
    throw InputError("unknown reachability option '" + key +
                     "' (known: interval_tolerance, zero_coefficient_tolerance, require_certificate)");
  }
  std::string error;
  if (!next.IsValid(&error)) throw InputError("reachability option " + key + ": " + error);
  options_ = next;
}

std::map<std::string, std::string> ReachabilitySolver::options() const {
  return {{"interval_tolerance", formatNumber(options_.analysis.interval_tolerance)},
          {"zero_coefficient_tolerance", formatNumber(options_.analysis.zero_coefficient_tolerance)},
          {"require_certificate", options_.require_certificate ? "true" : "false"}};
}

SolveResult ReachabilitySolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& /*x0*/) {
  SolveResult result;
  const auto* path_problem = dynamic_cast<const PathParameterProblem*>(&problem);
  if (path_problem == nullptr) {
    result.status = SolveStatus::kUnsupported;
    result.message = "reachability solves PathParameterProblem instances only, not '" + problem.name() + "'";
    return result;
  }
  const PathParameterData& data = path_problem->data();
  if (path_problem->objectiveSpec().kind != PathObjective::kTime) {
    // "path_parameter/time-energy" passes the name prefix but is not ours.
    result.status = SolveStatus::kUnsupported;
    result.message = "reachability solves the time-optimal objective only, not '" +
                     std::string(toString(path_problem->objectiveSpec().kind)) + "'";
    return result;
  }

  const auto start = std::chrono::steady_clock::now();
  const TimeOptimalProfile profile = computeTimeOptimalProfile(path_problem->pathConstraints(), data, options_.analysis);
  result.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.setup_ms = 0.0;
  result.iterations = 1;  // one backward and two forward passes, no iteration
  result.message = profile.message;

  if (!profile.report.feasible) {
    result.status = SolveStatus::kInfeasible;
    result.solver_status = "infeasible";
    return result;
  }
  if (profile.b.size() == 0) {  // unbounded, or a numerical loss of controllability
    result.status = SolveStatus::kSolverError;
    result.solver_status = "no_profile";
    return result;
  }
  if (!std::isfinite(profile.duration)) {
    result.status = SolveStatus::kInfeasible;
    result.solver_status = "infinite_duration";
    return result;
  }
  result.x = path_problem->pack(profile.a, profile.b);
  if (!profile.optimality_certified && options_.require_certificate) {
    result.status = SolveStatus::kSolverError;
    result.solver_status = "uncertified";
    return result;
  }
  if (profile.exceeds_t_catch) {
    result.status = profile.optimality_certified ? SolveStatus::kInfeasible : SolveStatus::kSolverError;
    result.solver_status = "exceeds_t_catch";
    if (profile.optimality_certified) result.x.resize(0);  // no point satisfies T <= T_catch
    return result;
  }
  result.status = SolveStatus::kOptimal;
  result.solver_status = profile.optimality_certified ? "certified" : "uncertified";
  return result;
}

}  // namespace catchopt
