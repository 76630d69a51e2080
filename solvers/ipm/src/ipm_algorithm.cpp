// The primal-dual interior-point iteration (WB06 Alg. A): a Newton step on
// the barrier problem with inertia correction, WB06's filter line search
// with a second-order correction, a cheap feasibility step and WB06's
// feasibility restoration phase when the line search fails, and the
// monotone barrier update. As OSQP's loop, the iteration is a sequence of
// named steps on a workspace prepared once (IpmWorkspace):
//
//   initialize -> { checkTermination, updateBarrier, computeNewtonStep,
//                   filterLineSearch, feasibilityStep, restorationPhase,
//                   acceptStep } until finished.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "ipm_internal.hpp"

namespace catchopt::detail::ipm {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// delta_c of the KKT matrix: keeps it quasi-definite with dependent rows.
constexpr double kDeltaC = 1e-10;
/// A step shorter than this makes no progress: a failed line search.
constexpr double kTinyStep = 1e-8;

/// What a step of the loop asks the loop to do next.
enum class Flow { kGoOn, kRestart, kFinished };

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Ends the run with a message formatted as std::to_string would (%f, %d),
// into the outcome's string (no allocation once its capacity suffices).
// Fixed variables' multipliers are their reduced gradients (make_parameter).
__attribute__((format(printf, 3, 4))) Flow finish(IpmWorkspace& ws, IpmOutcome::Kind kind, const char* format,
                                                   ...) {
  char text[512];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text, sizeof text, format, arguments);
  va_end(arguments);
  SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  IpmOutcome& outcome = ws.outcome;
  const int n = p.n;
  outcome.kind = kind;
  outcome.message.assign(text);
  outcome.has_point = true;
  outcome.x = it.w.head(n);
  outcome.multipliers = p.row_scale.cwiseProduct(it.y) / p.objective_scale;
  outcome.lower_bound_multipliers = it.z_lower.head(n) / p.objective_scale;
  outcome.upper_bound_multipliers = it.z_upper.head(n) / p.objective_scale;
  p.objectiveGradient(it.w, it.gradient);
  ws.full_gradient = p.objective_scale * p.gradient_x;
  const SparsityPattern& pattern = ws.problem->jacobianStructure();
  for (int e = 0; e < pattern.size(); ++e) {
    const auto u = static_cast<std::size_t>(e);
    ws.full_gradient[pattern.cols[u]] += p.jacobian_values[e] * it.y[pattern.rows[u]];
  }
  for (int i = 0; i < n; ++i) {
    if (!p.fixed[static_cast<std::size_t>(i)]) continue;
    outcome.lower_bound_multipliers[i] = std::max(ws.full_gradient[i], 0.0) / p.objective_scale;
    outcome.upper_bound_multipliers[i] = std::max(-ws.full_gradient[i], 0.0) / p.objective_scale;
  }
  return Flow::kFinished;
}

// Ends the run before there is an iterate to report.
bool failAtStart(IpmWorkspace& ws, const char* message) {
  ws.outcome.kind = IpmOutcome::Kind::kError;
  ws.outcome.message.assign(message);
  ws.outcome.has_point = false;
  return false;
}

void evaluate(IpmWorkspace& ws, Iterate& at) {
  SlackProblem& p = ws.p;
  at.objective = p.objective(at.w);
  p.objectiveGradient(at.w, at.gradient);
  p.residual(at.w, at.c);
  p.evaluateJacobian(at.w);
  p.jacobianTransposeTimes(at.y, at.jty);
}

// Scaled optimality error of the barrier problem (WB06 eq. 5); barrier = 0
// is the NLP's own error. Leaves the distances to the bounds in ws.
double optimalityError(IpmWorkspace& ws, const Iterate& at, double barrier, double* constraint_part) {
  constexpr double kSMax = 100.0;
  const SlackProblem& p = ws.p;
  const int n = p.n, m = p.m, nw = p.nw;
  slacks(p, at.w, ws.to_lower, ws.to_upper);
  ws.dual_residual = at.gradient + at.jty - at.z_lower + at.z_upper;
  for (int i = 0; i < nw; ++i) ws.dual_residual[i] += boundDamping(p, i, barrier);
  for (int i = 0; i < n; ++i) {
    if (p.fixed[static_cast<std::size_t>(i)]) ws.dual_residual[i] = 0.0;
  }
  double complementarity = 0.0;
  for (int i = 0; i < nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (p.has_lower[u]) complementarity = std::max(complementarity, std::abs(at.z_lower[i] * ws.to_lower[i] - barrier));
    if (p.has_upper[u]) complementarity = std::max(complementarity, std::abs(at.z_upper[i] * ws.to_upper[i] - barrier));
  }
  const double z_norm = at.z_lower.lpNorm<1>() + at.z_upper.lpNorm<1>();
  const double s_d = std::max(kSMax, (at.y.lpNorm<1>() + z_norm) / std::max(1, m + ws.bound_count)) / kSMax;
  const double s_c = std::max(kSMax, z_norm / std::max(1, ws.bound_count)) / kSMax;
  const double primal = m > 0 ? at.c.lpNorm<Eigen::Infinity>() : 0.0;
  if (constraint_part != nullptr) *constraint_part = primal;
  return std::max({ws.dual_residual.lpNorm<Eigen::Infinity>() / s_d, primal, complementarity / s_c});
}

// Largest violation of the original rows (unscaled): the slacks are
// strictly inside their bounds, so |g_k - s_k / d_k| bounds it.
double unscaledViolation(const IpmWorkspace& ws, const Iterate& at) {
  double violation = 0.0;
  for (int k = 0; k < ws.p.m; ++k) violation = std::max(violation, std::abs(at.c[k]) / ws.p.row_scale[k]);
  return violation;
}

double dualityGap(IpmWorkspace& ws, const Iterate& at) {
  const SlackProblem& p = ws.p;
  slacks(p, at.w, ws.to_lower, ws.to_upper);
  double gap = 0.0;
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (p.has_lower[u]) gap += at.z_lower[i] * ws.to_lower[i];
    if (p.has_upper[u]) gap += at.z_upper[i] * ws.to_upper[i];
  }
  return gap;
}

// Slacks on the rows' values at x = w.head(n) (p.g already holds g(x)),
// pushed inside their bounds.
void placeSlacks(IpmWorkspace& ws, double push, bool relative) {
  SlackProblem& p = ws.p;
  for (int k = 0; k < p.m; ++k) {
    const int j = p.slack_of_row[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    const auto u = static_cast<std::size_t>(j);
    ws.it.w[j] = pushInside(p.row_scale[k] * p.g[k], p.w_lower[j], p.w_upper[j], p.has_lower[u], p.has_upper[u], push,
                            relative);
  }
}

// Bound multipliers of a warm start: the given ones (at least push) and,
// from slack stationarity -y_k - z_L + z_U = 0, the slacks' ones.
void warmStartDuals(IpmWorkspace& ws, double push, const Eigen::VectorXd& multipliers,
                    const Eigen::VectorXd& lower_bound_multipliers, const Eigen::VectorXd& upper_bound_multipliers) {
  const SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  for (int k = 0; k < p.m; ++k) it.y[k] = multipliers[k] * p.objective_scale / p.row_scale[k];
  for (int i = 0; i < p.n; ++i) {
    it.z_lower[i] = std::max(lower_bound_multipliers[i] * p.objective_scale, push);
    it.z_upper[i] = std::max(upper_bound_multipliers[i] * p.objective_scale, push);
  }
  for (int k = 0; k < p.m; ++k) {
    const int j = p.slack_of_row[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    it.z_lower[j] = std::max(-it.y[k], push);
    it.z_upper[j] = std::max(it.y[k], push);
  }
}

// The start point pushed inside its bounds (WB06 sec. 3.6), the scaling at
// it, the duals (cold: ones; warm: given) and the loop's state.
bool initialize(IpmWorkspace& ws, const IpmSettings& settings, const Eigen::Ref<const Eigen::VectorXd>& x0,
                const Eigen::VectorXd& multipliers, const Eigen::VectorXd& lower_bound_multipliers,
                const Eigen::VectorXd& upper_bound_multipliers) {
  SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  const int n = p.n;
  const double push = settings.warm ? settings.options.warm_start_bound_push : settings.options.bound_push;
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    it.w[i] = p.fixed[u] ? p.w_lower[i]
                         : pushInside(x0[i], p.w_lower[i], p.w_upper[i], p.has_lower[u], p.has_upper[u], push, !settings.warm);
  }
  if (settings.options.nlp_scaling) p.computeScaling(it.w.head(n));
  ws.problem->constraints(it.w.head(n), p.g);
  placeSlacks(ws, push, !settings.warm);
  if (!it.w.allFinite()) return failAtStart(ws, "start point or constraints at the start are not finite");
  it.y.setZero();
  if (settings.warm) {
    warmStartDuals(ws, push, multipliers, lower_bound_multipliers, upper_bound_multipliers);
  } else {
    it.z_lower.setOnes();
    it.z_upper.setOnes();
  }
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (!p.has_lower[u]) it.z_lower[i] = 0.0;
    if (!p.has_upper[u]) it.z_upper[i] = 0.0;
  }
  evaluate(ws, it);
  if (!std::isfinite(it.objective) || !it.c.allFinite() || !it.gradient.allFinite()) {
    return failAtStart(ws, "objective or constraints not finite at the start point");
  }
  IpmLoopState& state = ws.state;
  state = IpmLoopState{};
  state.mu = settings.mu_init;
  // Below WB06's tol / 10: the duality gap at the barrier floor is about
  // mu times the number of bounds (~14 N here), and the termination test
  // asks for a gap of tol relative to f.
  state.mu_min = settings.options.tolerance / (10.0 * std::max(1, ws.bound_count));
  ws.filter.clear();
  return true;
}

// Converged, out of iterations or out of time (then finished).
Flow checkTermination(IpmWorkspace& ws, const IpmSettings& settings, int iteration) {
  const double tol = settings.options.tolerance;
  double primal_error = 0.0;
  const double error = optimalityError(ws, ws.it, 0.0, &primal_error);
  if (!std::isfinite(error)) return finish(ws, IpmOutcome::Kind::kError, "non-finite optimality error");
  // Besides WB06's test, the duality gap sum z (w - w_bound) must be small
  // relative to f: it bounds how far f is above the optimum of a convex
  // problem, and with ~14 N bounds a complementarity of tol each would
  // leave the objective off by ~1e-6 relative.
  if (error <= tol && unscaledViolation(ws, ws.it) <= settings.options.constraint_violation_tolerance &&
      dualityGap(ws, ws.it) <= tol * std::max(1.0, std::abs(ws.it.objective))) {
    const int restorations = ws.state.restorations;
    if (restorations > 0) {
      return finish(ws, IpmOutcome::Kind::kOptimal, "converged: scaled error %f, %d restoration phases", error,
                    restorations);
    }
    return finish(ws, IpmOutcome::Kind::kOptimal, "converged: scaled error %f", error);
  }
  if (iteration >= settings.options.max_iterations) {
    return finish(ws, IpmOutcome::Kind::kIterationLimit, "iteration limit %d", iteration);
  }
  if (secondsSince(ws.state.start_time) > settings.options.max_cpu_time_s) {
    return finish(ws, IpmOutcome::Kind::kTimeLimit, "time limit");
  }
  return Flow::kGoOn;
}

// Monotone barrier update (WB06 eq. 7), several decreases at once allowed,
// and the fraction-to-the-boundary parameter tau for the new mu.
void updateBarrier(IpmWorkspace& ws) {
  constexpr double kKappaEpsilon = 10.0, kKappaMu = 0.2, kThetaMu = 1.5;
  IpmLoopState& state = ws.state;
  while (state.mu > state.mu_min && optimalityError(ws, ws.it, state.mu, nullptr) <= kKappaEpsilon * state.mu) {
    state.mu = std::max(state.mu_min, std::min(kKappaMu * state.mu, std::pow(state.mu, kThetaMu)));
    ws.filter.clear();  // a new barrier problem (WB06 sec. 3.3)
  }
  state.tau = std::max(0.99, 1.0 - state.mu);
}

// Factorizes K with the smallest delta_w that gives the right inertia
// (WB06 sec. 3.1, Alg. IC). False if no delta_w up to 1e40 does.
bool factorizeWithInertiaCorrection(IpmWorkspace& ws) {
  IpmLoopState& state = ws.state;
  double delta_w = 0.0;
  if (ws.kkt.factorize(ws.p, ws.sigma, delta_w, kDeltaC) == FactorStatus::kOk) return true;
  const bool first = state.delta_w_last == 0.0;
  delta_w = first ? 1e-4 : std::max(1e-20, state.delta_w_last / 3.0);
  while (ws.kkt.factorize(ws.p, ws.sigma, delta_w, kDeltaC) != FactorStatus::kOk) {
    delta_w *= first ? 100.0 : 8.0;
    if (delta_w > 1e40) return false;
  }
  state.delta_w_last = delta_w;
  return true;
}

// Newton step on the barrier problem (WB06 eq. 13 with z eliminated): the
// KKT system assembled and solved, the bound multipliers' step, and the
// largest steps the fraction to the boundary allows.
Flow computeNewtonStep(IpmWorkspace& ws) {
  SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  IpmLoopState& state = ws.state;
  const int nw = p.nw, m = p.m;
  const double mu = state.mu;
  p.evaluateHessian(it.w, it.y);
  slacks(p, it.w, ws.to_lower, ws.to_upper);
  for (int i = 0; i < nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    ws.sigma[i] = (p.has_lower[u] ? it.z_lower[i] / ws.to_lower[i] : 0.0) +
                  (p.has_upper[u] ? it.z_upper[i] / ws.to_upper[i] : 0.0);
    ws.barrier_gradient[i] = it.gradient[i] - (p.has_lower[u] ? mu / ws.to_lower[i] : 0.0) +
                             (p.has_upper[u] ? mu / ws.to_upper[i] : 0.0) + boundDamping(p, i, mu);
    if (p.fixed[u]) ws.barrier_gradient[i] = 0.0;
  }
  ws.rhs.head(nw) = -(ws.barrier_gradient + it.jty);
  ws.rhs.tail(m) = -it.c;
  if (!factorizeWithInertiaCorrection(ws)) {
    return finish(ws, IpmOutcome::Kind::kError, "KKT matrix could not be corrected");
  }
  ws.kkt.solve(ws.rhs, ws.sol);
  if (!ws.sol.allFinite()) return finish(ws, IpmOutcome::Kind::kError, "non-finite Newton step");
  ws.dw = ws.sol.head(nw);
  ws.dy = ws.sol.tail(m);
  for (int i = 0; i < nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    ws.dzl[i] = p.has_lower[u] ? mu / ws.to_lower[i] - it.z_lower[i] - it.z_lower[i] / ws.to_lower[i] * ws.dw[i] : 0.0;
    ws.dzu[i] = p.has_upper[u] ? mu / ws.to_upper[i] - it.z_upper[i] + it.z_upper[i] / ws.to_upper[i] * ws.dw[i] : 0.0;
  }
  ws.trial_lower = ws.dw;
  ws.trial_upper = -ws.dw;
  state.alpha_max = std::min(fractionToBoundary(ws.to_lower, ws.trial_lower, state.tau),
                             fractionToBoundary(ws.to_upper, ws.trial_upper, state.tau));
  state.alpha_z = std::min(fractionToBoundary(it.z_lower, ws.dzl, state.tau),
                           fractionToBoundary(it.z_upper, ws.dzu, state.tau));
  return Flow::kGoOn;
}

// Acceptance of a trial point (theta_t, phi_t) at step length a by the
// filter and the switching condition (WB06 eqs. 18-22); records whether
// the step was of f-type.
bool acceptable(IpmWorkspace& ws, double theta_t, double phi_t, double a) {
  constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-5, kSwitchDelta = 1.0, kSPhi = 2.3, kSTheta = 1.1;
  IpmLoopState& state = ws.state;
  if (!std::isfinite(phi_t) || !(theta_t <= state.theta_max)) return false;
  for (const auto& [filter_theta, filter_phi] : ws.filter) {
    if (theta_t >= filter_theta && phi_t >= filter_phi) return false;
  }
  state.f_type_step = state.slope < 0.0 && state.theta <= state.theta_min &&
                      a * std::pow(-state.slope, kSPhi) > kSwitchDelta * std::pow(state.theta, kSTheta);
  if (state.f_type_step) return phi_t <= state.phi_now + 1e-4 * a * state.slope;  // Armijo (WB06 eq. 20)
  return theta_t <= (1.0 - kGammaTheta) * state.theta || phi_t <= state.phi_now - kGammaPhi * state.theta;
}

// Largest step along direction (dim nw) that keeps tau of every distance
// to the bounds.
double stepToBoundary(IpmWorkspace& ws, const Eigen::VectorXd& direction) {
  ws.trial_lower = direction;
  ws.trial_upper = -direction;
  return std::min(fractionToBoundary(ws.to_lower, ws.trial_lower, ws.state.tau),
                  fractionToBoundary(ws.to_upper, ws.trial_upper, ws.state.tau));
}

// Evaluates the trial point ws.trial_w and asks the filter.
bool tryTrialPoint(IpmWorkspace& ws, double a) {
  SlackProblem& p = ws.p;
  p.residual(ws.trial_w, ws.trial_c);
  double phi = barrierObjective(p, ws.trial_w, p.objective(ws.trial_w), ws.state.mu);
  if (!ws.trial_c.allFinite()) phi = kInf;
  return acceptable(ws, ws.trial_c.lpNorm<1>(), phi, a);
}

// Second-order correction (Nocedal-Wright 18.4): a least-norm step back
// onto the linearized constraints at the rejected trial point ws.trial_c.
bool secondOrderCorrection(IpmWorkspace& ws, double alpha) {
  const int nw = ws.p.nw, m = ws.p.m;
  ws.soc_rhs.setZero();
  ws.soc_rhs.tail(m) = -ws.trial_c;
  ws.kkt.solve(ws.soc_rhs, ws.soc_sol);
  ws.step = alpha * ws.dw + ws.soc_sol.head(nw);
  if (stepToBoundary(ws, ws.step) < 1.0) return false;
  ws.trial_w = ws.it.w + ws.step;
  return tryTrialPoint(ws, alpha);
}

// Backtracking filter line search (WB06 sec. 2.3) from alpha_max; the
// accepted point is left in ws.trial_w.
void filterLineSearch(IpmWorkspace& ws) {
  const SlackProblem& p = ws.p;
  const Iterate& it = ws.it;
  IpmLoopState& state = ws.state;
  state.theta = it.c.lpNorm<1>();
  state.phi_now = barrierObjective(p, it.w, it.objective, state.mu);
  state.slope = ws.barrier_gradient.dot(ws.dw);
  if (state.theta_reference < 0.0) state.theta_reference = std::max(1.0, state.theta);
  state.theta_min = 1e-4 * state.theta_reference;
  state.theta_max = 1e4 * state.theta_reference;
  state.f_type_step = false;
  state.accepted = false;
  state.restored = false;
  state.alpha = state.alpha_max;
  for (int trial = 0; trial < 60 && state.alpha > 1e-16; ++trial) {
    ws.trial_w = it.w + state.alpha * ws.dw;
    if (tryTrialPoint(ws, state.alpha)) {
      state.accepted = true;
      return;
    }
    if (trial == 0 && ws.trial_c.allFinite() && p.m > 0 && secondOrderCorrection(ws, state.alpha)) {
      state.accepted = true;
      return;
    }
    state.alpha *= 0.5;
  }
}

// After a failed line search with the rows violated, a cheap feasibility
// step before the restoration phase: the least-norm Newton step on c alone
// (Gauss-Newton on ||c||^2 in the metric of the barrier Hessian), accepted
// on a decrease of theta. When it cannot decrease theta either, the
// restoration phase takes over.
void feasibilityStep(IpmWorkspace& ws) {
  SlackProblem& p = ws.p;
  IpmLoopState& state = ws.state;
  if (!((!state.accepted || state.alpha < kTinyStep) && p.m > 0 && state.theta > 0.0)) return;
  ws.soc_rhs.setZero();
  ws.soc_rhs.tail(p.m) = -ws.it.c;
  ws.kkt.solve(ws.soc_rhs, ws.soc_sol);
  ws.step = ws.soc_sol.head(p.nw);
  for (double a = stepToBoundary(ws, ws.step); a > kTinyStep; a *= 0.5) {
    ws.trial_w = ws.it.w + a * ws.step;
    p.residual(ws.trial_w, ws.trial_c);
    if (ws.trial_c.allFinite() && std::isfinite(p.objective(ws.trial_w)) &&
        ws.trial_c.lpNorm<1>() <= (1.0 - 1e-4 * a) * state.theta) {
      state.restored = true;
      state.alpha = a;
      state.accepted = true;
      ws.dy.setZero();
      ws.filter.clear();
      return;
    }
  }
}

// Restarts the barrier problem at the restored point x (dim n): slacks on
// the rows' values, multipliers reset (the next Newton step re-estimates y
// in full), bound multipliers at complementarity mu.
Flow restartAt(IpmWorkspace& ws, const IpmSettings& settings, const Eigen::VectorXd& x) {
  SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  const double mu = ws.state.mu;
  it.w.head(p.n) = x;
  ws.problem->constraints(x, p.g);
  placeSlacks(ws, settings.options.warm_start_bound_push, false);
  it.y.setZero();
  slacks(p, it.w, ws.to_lower, ws.to_upper);
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    it.z_lower[i] = p.has_lower[u] ? mu / ws.to_lower[i] : 0.0;
    it.z_upper[i] = p.has_upper[u] ? mu / ws.to_upper[i] : 0.0;
  }
  ws.filter.clear();
  ws.state.failed_line_searches = 0;
  evaluate(ws, it);
  if (!std::isfinite(it.objective) || !it.c.allFinite()) {
    return finish(ws, IpmOutcome::Kind::kError, "objective or constraints not finite after restoration");
  }
  return Flow::kRestart;
}

// Three failed line searches in a row with the rows violated: the
// restoration phase (WB06 sec. 3.3, ipm_restoration.cpp) either finds a
// less violated point to go on from or proves the rows locally infeasible.
// So does a violation that has not fallen by 1 % in 25 iterations while
// the accepted steps are tiny (alpha < 1e-4): on an infeasible problem the
// filter keeps accepting ever shorter steps that barely move, and no line
// search fails outright. (Slow but feasible progress near active bounds
// keeps longer steps and does not trigger it.)
Flow restorationPhase(IpmWorkspace& ws, const IpmSettings& settings, int iteration) {
  IpmLoopState& state = ws.state;
  const double violation_now = unscaledViolation(ws, ws.it);
  if (violation_now < 0.99 * state.best_violation) {
    state.best_violation = violation_now;
    state.best_violation_iteration = iteration;
  }
  // An iteration that was ever nearly feasible has found the feasible set:
  // no probe then.
  const double near_feasible = std::sqrt(settings.options.constraint_violation_tolerance);
  const bool violation_stalled =
      iteration - state.best_violation_iteration >= 25 && state.alpha < 1e-4 && state.best_violation > near_feasible;
  const bool line_search_stuck = (!state.accepted || state.alpha < kTinyStep) && state.failed_line_searches >= 2;
  if (!((line_search_stuck || violation_stalled) && settings.allow_restoration && ws.p.m > 0 &&
        violation_now > near_feasible)) {
    return Flow::kGoOn;
  }
  state.best_violation_iteration = iteration;
  if (state.restorations >= settings.max_restorations) {
    return finish(ws, IpmOutcome::Kind::kError, "line search failed after %d restoration phases (violation %f)",
                  state.restorations, unscaledViolation(ws, ws.it));
  }
  ++state.restorations;
  IpmSettings inner = settings;
  inner.options.max_cpu_time_s = std::max(0.0, settings.options.max_cpu_time_s - secondsSince(state.start_time));
  const RestorationOutcome restored =
      restoreFeasibility(*ws.problem, ws.p.row_scale, ws.it.w.head(ws.p.n), state.mu, inner);
  ws.outcome.restoration_iterations += restored.iterations;
  if (restored.kind == RestorationOutcome::Kind::kLocallyInfeasible) {
    ws.it.w.head(ws.p.n) = restored.x;
    return finish(ws, IpmOutcome::Kind::kInfeasible, "%s", restored.message.c_str());
  }
  // After a stall the restoration only probes for infeasibility: the main
  // iteration goes on from where it was. After a stuck line search it
  // restarts from the restored point, or there is nothing left to try.
  if (!line_search_stuck) return Flow::kGoOn;
  if (restored.kind == RestorationOutcome::Kind::kFailed) {
    return finish(ws, IpmOutcome::Kind::kError, "%s", restored.message.c_str());
  }
  return restartAt(ws, settings, restored.x);
}

// Moves to the accepted point (or, after a failed line search, the
// shortest tried step), augments the filter, and keeps Sigma within a
// factor kappa_Sigma of mu X^-2 (WB06 eq. 16).
Flow acceptStep(IpmWorkspace& ws) {
  constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-5, kKappaSigma = 1e10;
  SlackProblem& p = ws.p;
  Iterate& it = ws.it;
  IpmLoopState& state = ws.state;
  const bool progress = state.accepted && state.alpha >= kTinyStep;
  if (!progress) {
    ++state.failed_line_searches;
    // Take the shortest tried step anyway rather than stop; ten such steps
    // in a row end the solve.
    ws.trial_w = it.w + state.alpha * ws.dw;
  } else {
    state.failed_line_searches = 0;
  }
  // Augment the filter after a step that was not of f-type (WB06 eq. 22).
  if (!state.accepted || !state.f_type_step) {
    ws.filter.emplace_back((1.0 - kGammaTheta) * state.theta, state.phi_now - kGammaPhi * state.theta);
  }
  it.w = ws.trial_w;
  it.y += state.alpha * ws.dy;
  if (!state.restored) {
    it.z_lower += state.alpha_z * ws.dzl;
    it.z_upper += state.alpha_z * ws.dzu;
  }
  evaluate(ws, it);
  if (!std::isfinite(it.objective) || !it.c.allFinite()) {
    return finish(ws, IpmOutcome::Kind::kError, "objective or constraints became non-finite");
  }
  const double mu = state.mu;
  slacks(p, it.w, ws.to_lower, ws.to_upper);
  for (int i = 0; i < p.nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (p.has_lower[u]) {
      it.z_lower[i] = std::clamp(it.z_lower[i], mu / (kKappaSigma * ws.to_lower[i]), kKappaSigma * mu / ws.to_lower[i]);
    }
    if (p.has_upper[u]) {
      it.z_upper[i] = std::clamp(it.z_upper[i], mu / (kKappaSigma * ws.to_upper[i]), kKappaSigma * mu / ws.to_upper[i]);
    }
  }
  if (state.failed_line_searches >= 10) {
    return finish(ws, IpmOutcome::Kind::kError, "line search cannot progress (violation %f)",
                  unscaledViolation(ws, it));
  }
  return Flow::kGoOn;
}

int countBounds(const SlackProblem& p) {
  return static_cast<int>(std::count(p.has_lower.begin(), p.has_lower.end(), 1) +
                          std::count(p.has_upper.begin(), p.has_upper.end(), 1));
}

}  // namespace

void IpmWorkspace::prepare(const NonlinearProgram& program, int max_iterations) {
  problem = &program;
  p.setup(program);
  kkt.setup(p);
  const int nw = p.nw, m = p.m, n = p.n;
  for (Eigen::VectorXd* v : {&it.w, &it.z_lower, &it.z_upper, &it.gradient, &it.jty, &to_lower, &to_upper, &sigma,
                             &barrier_gradient, &dw, &dzl, &dzu, &dual_residual, &trial_w, &trial_lower, &trial_upper,
                             &step}) {
    v->resize(nw);
  }
  for (Eigen::VectorXd* v : {&it.y, &it.c, &dy, &trial_c, &outcome.multipliers}) v->resize(m);
  for (Eigen::VectorXd* v : {&rhs, &sol, &soc_rhs, &soc_sol}) v->resize(nw + m);
  for (Eigen::VectorXd* v : {&full_gradient, &outcome.x, &outcome.lower_bound_multipliers,
                             &outcome.upper_bound_multipliers}) {
    v->resize(n);
  }
  // At most one filter entry per iteration; messages fit 512 characters.
  filter.reserve(static_cast<std::size_t>(std::max(0, max_iterations)) + 1);
  outcome.message.reserve(512);
  bound_count = countBounds(p);
}

void IpmWorkspace::refresh(int max_iterations) {
  if (!p.readBounds()) {
    prepare(*problem, max_iterations);
    return;
  }
  kkt.refreshUsage(p);
  bound_count = countBounds(p);
}

const IpmOutcome& runInteriorPoint(IpmWorkspace& ws, const IpmSettings& settings,
                                   const Eigen::Ref<const Eigen::VectorXd>& x0, const Eigen::VectorXd& multipliers,
                                   const Eigen::VectorXd& lower_bound_multipliers,
                                   const Eigen::VectorXd& upper_bound_multipliers) {
  const auto start_time = std::chrono::steady_clock::now();
  ws.outcome.iterations = 0;
  ws.outcome.restoration_iterations = 0;
  if (!initialize(ws, settings, x0, multipliers, lower_bound_multipliers, upper_bound_multipliers)) return ws.outcome;
  ws.state.start_time = start_time;
  for (int iteration = 0;; ++iteration) {
    ws.outcome.iterations = iteration;
    if (checkTermination(ws, settings, iteration) == Flow::kFinished) return ws.outcome;
    updateBarrier(ws);
    if (computeNewtonStep(ws) == Flow::kFinished) return ws.outcome;
    filterLineSearch(ws);
    feasibilityStep(ws);
    const Flow restoration = restorationPhase(ws, settings, iteration);
    if (restoration == Flow::kFinished) return ws.outcome;
    if (restoration == Flow::kRestart) continue;
    if (acceptStep(ws) == Flow::kFinished) return ws.outcome;
  }
}

IpmOutcome runInteriorPoint(const NonlinearProgram& problem, const IpmSettings& settings, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& multipliers, const Eigen::VectorXd& lower_bound_multipliers,
                            const Eigen::VectorXd& upper_bound_multipliers) {
  IpmWorkspace workspace;
  workspace.prepare(problem, settings.options.max_iterations);
  return runInteriorPoint(workspace, settings, x0, multipliers, lower_bound_multipliers, upper_bound_multipliers);
}

}  // namespace catchopt::detail::ipm
