#pragma once
// The time-energy Pareto front of a scenario (experiments/studies/pareto.yaml,
// results/pareto): the duration T against the normalized thermal energy E of
// the optima between the time optimum (T_min, E_time) and the energy optimum
// with T free (T_energy, E_min), by two methods:
//  - weighted sum: min T + gamma E (objective time-energy) over log-spaced
//    gamma; it reaches only the points of the front's convex hull;
//  - epsilon constraint: min E s.t. T <= T_catch over T_catch between T_min
//    and T_energy; it reaches every point of the front.
// Because the problem is convex and T is a convex function of the profile,
// E*(T_catch) = min {E : T <= T_catch} is convex and non-increasing in
// T_catch (the perturbation function of a convex programme, Boyd and
// Vandenberghe 2004, sec. 5.6.1): the study checks both on the solves.
//
// The knee is the point of the front farthest below the chord joining its
// two ends, in coordinates that map the ends to (0, 1) and (1, 0):
// x = (T - T_min) / (T_energy - T_min), y = (E - E_min) / (E_time - E_min),
// distance (1 - x - y) / sqrt(2).

#include <string>
#include <vector>

#include "catchopt/experiments/scenario.hpp"
#include "catchopt/experiments/study_records.hpp"
#include "catchopt/experiments/sweep_spec.hpp"

namespace catchopt::experiments {

/// The study file's `pareto:` section.
struct ParetoStudySpec {
  std::string source;                   ///< the study file
  std::string description;
  std::vector<std::string> scenarios;   ///< scenario files (absolute), e.g. reference.yaml, report_ball.yaml
  std::vector<std::string> torque_limits = {"peak", "holding"};
  std::vector<Discretization> discretizations = {Discretization::kSafe, Discretization::kMidpoint};
  double gamma_min = 1e-4, gamma_max = 1e4;  ///< weights of E, log-spaced
  int gamma_count = 33;
  /// Interior T_catch values of the epsilon form, evenly spaced strictly
  /// between T_min and T_energy (the ends are the two optima themselves).
  int epsilon_count = 15;
  std::string solver = "conic";        ///< every point of the front
  std::string check_solver = "ipopt";  ///< re-solves the ends and check_gammas
  std::vector<double> check_gammas = {0.01, 1.0, 100.0};

  bool IsValid(std::string* error) const;
};

/// Reads a study file (pareto: section, strict keys). Throws InputError.
ParetoStudySpec loadParetoStudySpec(const std::string& path);

struct ParetoPoint {
  std::string method;  ///< "time", "energy", "gamma", "epsilon"
  double parameter = 0.0;  ///< gamma, or T_catch for "epsilon" (0 for the ends)
  std::string status;
  double duration = 0.0, energy = 0.0;  ///< the verifier's T [s] and E [s]
};

struct ParetoCheck {
  std::string method;  ///< "time", "energy" or "gamma"
  double parameter = 0.0;
  std::string status;  ///< the check solver's
  double objective = 0.0, check_objective = 0.0;  ///< the study solver's and the check solver's (verified)
  double relativeGap() const;
};

struct ParetoFront {
  std::string scenario;  ///< the scenario file's stem, e.g. "reference"
  std::string torque_limits;
  Discretization discretization = Discretization::kSafe;
  double ball_t_catch = -1.0;  ///< the ball's flight time for a ball scenario, else < 0
  ParetoPoint time_optimal, energy_optimal;
  std::vector<ParetoPoint> gamma;    ///< in increasing gamma
  std::vector<ParetoPoint> epsilon;  ///< in increasing T_catch
  std::vector<ParetoCheck> checks;

  // Analysis (analyzeParetoFront), over the optimal points only.
  bool complete = false;  ///< both ends optimal and every point optimal
  /// The largest rise of E from one point to the next in increasing T over
  /// every point of both methods, relative to E_time - E_min (<= 0: monotone).
  double max_energy_rise = 0.0;
  /// The largest drop of the slope dE/dT along the epsilon chain (ends
  /// included), in normalized coordinates (<= 0: convex).
  double max_slope_drop = 0.0;
  /// The largest height of a weighted-sum point above the epsilon chain's
  /// piecewise-linear interpolation, relative to E_time - E_min (a convex
  /// front keeps every weighted-sum point on or below its chords).
  double max_gamma_above_chain = 0.0;
  ParetoPoint knee;
  double knee_x = 0.0, knee_y = 0.0, knee_distance = 0.0;
  double max_check_gap = 0.0;  ///< largest relativeGap() of the checks

  /// Tolerances of the verdicts (relative, against the solvers' accuracy).
  static constexpr double kMonotoneTolerance = 1e-6, kConvexTolerance = 1e-4;
  bool monotone() const { return complete && max_energy_rise <= kMonotoneTolerance; }
  bool convex() const {
    return complete && max_slope_drop <= kConvexTolerance && max_gamma_above_chain <= kConvexTolerance;
  }
  std::string label() const;  ///< "reference;holding;safe"
};

/// The front of one scenario, limit set and discretization: the two optima,
/// the weighted sums, the epsilon constraints (all by spec.solver, T_catch
/// otherwise left out) and the checks (spec.check_solver), analysed. Each
/// solve is appended to records. base is the scenario as loaded (its
/// torque_limits and discretization already set). Throws InputError only for
/// bad input; a failed solve is a point with its status.
ParetoFront computeParetoFront(const Scenario& base, const std::string& scenario_name, const ParetoStudySpec& spec,
                               std::vector<StudyRecord>& records);

/// Fills the analysis fields of front from its points.
void analyzeParetoFront(ParetoFront& front);

/// Every front of the spec: scenario x torque_limits x discretization, each
/// scenario read with overrides (e.g. reportProblemOverrides()) and then its
/// limits and discretization set.
std::vector<ParetoFront> runParetoStudy(const ParetoStudySpec& spec,
                                        const std::vector<std::pair<std::string, ParameterValue>>& overrides,
                                        std::vector<StudyRecord>& records);

}  // namespace catchopt::experiments
