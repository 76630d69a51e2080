#include "catchopt/problems/solve_result.hpp"

#include <array>
#include <utility>

namespace catchopt {

namespace {
constexpr std::array<std::pair<SolveStatus, std::string_view>, 7> kStatusNames{{
    {SolveStatus::kOptimal, "optimal"},
    {SolveStatus::kInfeasible, "infeasible"},
    {SolveStatus::kIterationLimit, "iteration_limit"},
    {SolveStatus::kSolverError, "solver_error"},
    {SolveStatus::kInvalidProblem, "invalid_problem"},
    {SolveStatus::kUnsupported, "unsupported"},
    {SolveStatus::kVerificationFailed, "verification_failed"},
}};
}  // namespace

std::string_view toString(SolveStatus status) {
  for (const auto& [value, name] : kStatusNames) {
    if (value == status) return name;
  }
  return "unknown";
}

std::optional<SolveStatus> solveStatusFromString(std::string_view name) {
  for (const auto& [value, text] : kStatusNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace catchopt
