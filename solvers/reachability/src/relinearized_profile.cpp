// The time-optimal profile with viscous friction by re-linearization
// (reachability_analysis.hpp, computeRelinearizedTimeOptimalProfile).
#include <algorithm>
#include <string>

#include "catchopt/problems/viscous_friction.hpp"
#include "catchopt/solvers/reachability_analysis.hpp"

namespace catchopt {

TimeOptimalProfile computeRelinearizedTimeOptimalProfile(const PathParameterData& data,
                                                         const ReachabilityOptions& options, int max_linearizations,
                                                         double b_tolerance) {
  if (!data.hasViscousFriction()) return computeTimeOptimalProfile(data, options);
  // The first reference: the greedy profile without the viscous term, as the
  // sequential convex programme starts from the Coulomb-only optimum.
  PathParameterData step = data;
  step.friction = Friction::kCoulomb;
  const TimeOptimalProfile coulomb = computeTimeOptimalProfile(step, options);
  step = data;
  if (!coulomb.report.feasible || coulomb.b.size() == 0) {
    // No reference to linearize at: the bound without one holds for every b.
    TimeOptimalProfile profile = computeTimeOptimalProfile(step, options);
    profile.message += " (viscous friction bounded without a reference: conservative)";
    return profile;
  }
  Eigen::VectorXd reference = coulomb.b;
  TimeOptimalProfile profile;
  for (int k = 1; k <= std::max(1, max_linearizations); ++k) {
    setViscousReference(step, reference);
    profile = computeTimeOptimalProfile(step, options);
    profile.viscous_linearizations = k;
    if (!profile.report.feasible || profile.b.size() == 0) break;
    const double change = (profile.b - reference).cwiseAbs().maxCoeff() / std::max(1.0, profile.b.maxCoeff());
    reference = profile.b;
    if (change <= b_tolerance) {
      profile.viscous_converged = true;
      break;
    }
  }
  profile.message += " (viscous friction linearized " + std::to_string(profile.viscous_linearizations) +
                     (profile.viscous_converged ? " times, converged)" : " times, not converged: conservative)");
  return profile;
}

}  // namespace catchopt
