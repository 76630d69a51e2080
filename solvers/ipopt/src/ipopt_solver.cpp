// IpoptSolver: options onto Ipopt, one solve, statuses onto SolveStatus.
#include "catchopt/solvers/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <utility>

#include "catchopt/core/error.hpp"
#include "ipopt_adapter.hpp"

namespace catchopt {

namespace {

const char* applicationStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

const char* solverReturnName(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND: return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "TOO_FEW_DEGREES_OF_FREEDOM";
    case Ipopt::INVALID_OPTION: return "INVALID_OPTION";
    case Ipopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case Ipopt::INTERNAL_ERROR: return "INTERNAL_ERROR";
    case Ipopt::UNASSIGNED: return "UNASSIGNED";
  }
  return "UNKNOWN";
}

SolveStatus normalize(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kOptimal;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kIterationLimit;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
      return SolveStatus::kInvalidProblem;
    default:
      return SolveStatus::kSolverError;
  }
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct IpoptSolver::Impl {
  /// The previous result's primal-dual point (setWarmStart).
  bool has_warm_start = false;
  detail::ipopt::StartPoint warm;
};

IpoptSolver::IpoptSolver() : impl_(std::make_unique<Impl>()) {}

IpoptSolver::IpoptSolver(const Options& options) : IpoptSolver() { setOptions(options); }

IpoptSolver::~IpoptSolver() = default;

void IpoptSolver::setWarmStart(const SolveResult& previous) {
  impl_->has_warm_start = false;
  const Eigen::Index n = previous.x.size();
  if (n == 0 || previous.lower_bound_multipliers.size() != n || previous.upper_bound_multipliers.size() != n) return;
  impl_->warm.x = previous.x;
  impl_->warm.lambda = previous.multipliers;
  impl_->warm.z_lower = previous.lower_bound_multipliers;
  impl_->warm.z_upper = previous.upper_bound_multipliers;
  impl_->warm.has_multipliers = true;
  impl_->has_warm_start = true;
}

void IpoptSolver::clearWarmStart() { impl_->has_warm_start = false; }

SolverCapabilities IpoptSolver::capabilities() const {
  SolverCapabilities capabilities;
  capabilities.uses_hessian = options_.hessian_approximation == "exact";
  return capabilities;
}

SolveResult IpoptSolver::solveImpl(const NonlinearProgram& problem, const Eigen::VectorXd& x0) {
  const auto setup_start = std::chrono::steady_clock::now();
  SolveResult result;
  result.options = options();

  const bool warm = options_.warm_start && impl_->has_warm_start &&
                    impl_->warm.x.size() == problem.numVariables() &&
                    impl_->warm.lambda.size() == problem.numConstraints();
  detail::ipopt::StartPoint start;
  if (warm) {
    start = impl_->warm;
  } else {
    start.x = x0;
  }

  // No console journal unless output was asked for: then nothing can print.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(options_.print_level > 0);
  Ipopt::SmartPtr<Ipopt::OptionsList> list = app->Options();
  list->SetStringValue("sb", "yes");
  list->SetIntegerValue("print_level", options_.print_level);
  list->SetNumericValue("tol", options_.tolerance);
  list->SetNumericValue("acceptable_tol", options_.acceptable_tolerance);
  list->SetNumericValue("constr_viol_tol", options_.constraint_violation_tolerance);
  list->SetIntegerValue("max_iter", options_.max_iterations);
  list->SetNumericValue("max_cpu_time", options_.max_cpu_time_s);
  list->SetStringValue("linear_solver", options_.linear_solver);
  list->SetStringValue("mu_strategy", options_.mu_strategy);
  list->SetStringValue("hessian_approximation", options_.hessian_approximation);
  list->SetStringValue("fixed_variable_treatment", options_.fixed_variable_treatment);
  list->SetStringValue("nlp_scaling_method", options_.nlp_scaling_method);
  // Ipopt solves with every bound relaxed by bound_relax_factor (1e-8
  // relative) and, with honor_original_bounds (3.11's default), then clips x
  // into the original bounds: a b_i that ends on an active speed bound
  // (b ~ 25 1/s^2) moves by ~2e-7 and breaks b_{i+1} - b_i = 2 a_i ds by as
  // much, above the verifier's 1e-7. Returned unclipped, the point is within
  // 1e-8 relative of every bound, inside the verifier's tolerances.
  list->SetStringValue("honor_original_bounds", "no");
  if (warm) {
    list->SetStringValue("warm_start_init_point", "yes");
    list->SetNumericValue("warm_start_bound_push", options_.warm_start_bound_push);
    list->SetNumericValue("warm_start_mult_bound_push", options_.warm_start_bound_push);
    list->SetNumericValue("mu_init", options_.warm_start_mu_init);
  }
  const Ipopt::ApplicationReturnStatus init = app->Initialize("");  // "": read no ipopt.opt
  if (init != Ipopt::Solve_Succeeded) {
    result.status = SolveStatus::kSolverError;
    result.solver_status = applicationStatusName(init);
    result.solver_status_code = static_cast<int>(init);
    result.message = std::string("Ipopt initialization failed: ") + result.solver_status;
    return result;
  }
  Ipopt::SmartPtr<detail::ipopt::NlpAdapter> adapter = new detail::ipopt::NlpAdapter(problem, std::move(start));
  result.setup_ms = millisecondsSince(setup_start);

  const auto solve_start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
  result.solve_ms = millisecondsSince(solve_start);

  result.status = normalize(status);
  result.solver_status = applicationStatusName(status);
  result.solver_status_code = static_cast<int>(status);
  const detail::ipopt::FinalPoint& final_point = adapter->finalPoint();
  result.message = std::string("Ipopt: ") + result.solver_status + " (SolverReturn " +
                   solverReturnName(final_point.status) + ")" + (warm ? ", warm start" : "");
  result.diagnostics["ipopt.solver_return"] = static_cast<double>(final_point.status);
  result.diagnostics["ipopt.warm_start"] = warm ? 1.0 : 0.0;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  if (final_point.x.size() == problem.numVariables()) {
    result.x = final_point.x;
    result.multipliers = final_point.lambda;
    result.lower_bound_multipliers = final_point.z_lower;
    result.upper_bound_multipliers = final_point.z_upper;
  }
  return result;
}

}  // namespace catchopt
