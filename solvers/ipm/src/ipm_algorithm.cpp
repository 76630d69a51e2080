// The primal-dual interior-point iteration (WB06 Alg. A with an l1 merit
// line search in place of the filter, Nocedal-Wright Alg. 19.2).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "ipm_internal.hpp"

namespace catchopt::ipm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

IpmOutcome runInteriorPoint(const NonlinearProgram& problem, const IpmSettings& settings, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& multipliers, const Eigen::VectorXd& lower_bound_multipliers,
                            const Eigen::VectorXd& upper_bound_multipliers) {
  const auto start_time = std::chrono::steady_clock::now();
  IpmOutcome outcome;
  SlackProblem p;
  p.setup(problem);
  const int n = p.n, m = p.m, nw = p.nw;

  // ---- Start point ----
  Iterate it;
  it.w.resize(nw);
  it.y.setZero(m);
  it.z_lower.setZero(nw);
  it.z_upper.setZero(nw);
  it.gradient.resize(nw);
  it.c.resize(m);
  it.jty.resize(nw);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    it.w[i] = p.fixed[u] ? p.w_lower[i]
                         : pushInside(x0[i], p.w_lower[i], p.w_upper[i], p.has_lower[u], p.has_upper[u],
                                      settings.warm ? settings.options.warm_start_bound_push : settings.options.bound_push, !settings.warm);
  }
  if (settings.options.nlp_scaling) p.computeScaling(it.w.head(n));
  problem.constraints(it.w.head(n), p.g);
  for (int k = 0; k < m; ++k) {
    const int j = p.slack_of_row[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    const auto u = static_cast<std::size_t>(j);
    it.w[j] = pushInside(p.row_scale[k] * p.g[k], p.w_lower[j], p.w_upper[j], p.has_lower[u], p.has_upper[u],
                         settings.warm ? settings.options.warm_start_bound_push : settings.options.bound_push, !settings.warm);
  }
  if (!it.w.allFinite()) {
    outcome.kind = IpmOutcome::Kind::kError;
    outcome.message = "start point or constraints at the start are not finite";
    return outcome;
  }
  double mu = settings.mu_init;
  if (settings.warm) {
    const double push = settings.options.warm_start_bound_push;
    for (int k = 0; k < m; ++k) it.y[k] = multipliers[k] * p.objective_scale / p.row_scale[k];
    for (int i = 0; i < n; ++i) {
      it.z_lower[i] = std::max(lower_bound_multipliers[i] * p.objective_scale, push);
      it.z_upper[i] = std::max(upper_bound_multipliers[i] * p.objective_scale, push);
    }
    // Slack stationarity -y_k - z_L + z_U = 0 gives the slack multipliers.
    for (int k = 0; k < m; ++k) {
      const int j = p.slack_of_row[static_cast<std::size_t>(k)];
      if (j < 0) continue;
      it.z_lower[j] = std::max(-it.y[k], push);
      it.z_upper[j] = std::max(it.y[k], push);
    }
  } else {
    it.z_lower.setOnes();
    it.z_upper.setOnes();
  }
  for (int i = 0; i < nw; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (!p.has_lower[u]) it.z_lower[i] = 0.0;
    if (!p.has_upper[u]) it.z_upper[i] = 0.0;
  }

  KktSystem kkt;
  kkt.setup(p);

  // ---- Workspace (sized once) ----
  Eigen::VectorXd to_lower(nw), to_upper(nw), sigma(nw), rhs(nw + m), sol(nw + m), dw(nw), dy(m), dzl(nw), dzu(nw);
  Eigen::VectorXd dual_residual(nw), trial_w(nw), trial_c(m), soc_rhs(nw + m), soc_sol(nw + m), trial_lower(nw),
      trial_upper(nw), barrier_gradient(nw), step(nw);
  const int bound_count = static_cast<int>(std::count(p.has_lower.begin(), p.has_lower.end(), 1) +
                                           std::count(p.has_upper.begin(), p.has_upper.end(), 1));

  auto evaluate = [&](Iterate& at) {
    at.objective = p.objective(at.w);
    p.objectiveGradient(at.w, at.gradient);
    p.residual(at.w, at.c);
    p.evaluateJacobian(at.w);
    p.jacobianTransposeTimes(at.y, at.jty);
  };

  // Scaled optimality error of the barrier problem (WB06 eq. 5); mu = 0 is
  // the NLP's own error.
  constexpr double kSMax = 100.0;
  auto optimalityError = [&](const Iterate& at, double barrier, double* constraint_part) {
    slacks(p, at.w, to_lower, to_upper);
    dual_residual = at.gradient + at.jty - at.z_lower + at.z_upper;
    for (int i = 0; i < nw; ++i) dual_residual[i] += boundDamping(p, i, barrier);
    for (int i = 0; i < n; ++i) {
      if (p.fixed[static_cast<std::size_t>(i)]) dual_residual[i] = 0.0;
    }
    double complementarity = 0.0;
    for (int i = 0; i < nw; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (p.has_lower[u]) complementarity = std::max(complementarity, std::abs(at.z_lower[i] * to_lower[i] - barrier));
      if (p.has_upper[u]) complementarity = std::max(complementarity, std::abs(at.z_upper[i] * to_upper[i] - barrier));
    }
    const double z_norm = at.z_lower.lpNorm<1>() + at.z_upper.lpNorm<1>();
    const double s_d = std::max(kSMax, (at.y.lpNorm<1>() + z_norm) / std::max(1, m + bound_count)) / kSMax;
    const double s_c = std::max(kSMax, z_norm / std::max(1, bound_count)) / kSMax;
    const double primal = m > 0 ? at.c.lpNorm<Eigen::Infinity>() : 0.0;
    if (constraint_part != nullptr) *constraint_part = primal;
    return std::max({dual_residual.lpNorm<Eigen::Infinity>() / s_d, primal, complementarity / s_c});
  };
  // Largest violation of the original rows (unscaled): the slacks are
  // strictly inside their bounds, so |g_k - s_k / d_k| bounds it.
  auto unscaledViolation = [&](const Iterate& at) {
    double violation = 0.0;
    for (int k = 0; k < m; ++k) violation = std::max(violation, std::abs(at.c[k]) / p.row_scale[k]);
    return violation;
  };

  auto dualityGap = [&](const Iterate& at) {
    slacks(p, at.w, to_lower, to_upper);
    double gap = 0.0;
    for (int i = 0; i < nw; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (p.has_lower[u]) gap += at.z_lower[i] * to_lower[i];
      if (p.has_upper[u]) gap += at.z_upper[i] * to_upper[i];
    }
    return gap;
  };

  evaluate(it);
  if (!std::isfinite(it.objective) || !it.c.allFinite() || !it.gradient.allFinite()) {
    outcome.kind = IpmOutcome::Kind::kError;
    outcome.message = "objective or constraints not finite at the start point";
    return outcome;
  }

  const double tol = settings.options.tolerance;
  // Below WB06's tol / 10: the duality gap at the barrier floor is about
  // mu times the number of bounds (~14 N here), and the termination test
  // below asks for a gap of tol relative to f.
  const double mu_min = tol / (10.0 * std::max(1, bound_count));
  std::vector<std::pair<double, double>> filter;  // (theta, phi) pairs, WB06 sec. 2.3
  double theta_reference = -1.0;                    // max(1, theta at the start)
  double delta_w_last = 0.0;
  const double delta_c = 1e-10;
  int failed_line_searches = 0;
  int restorations = 0;
  double best_violation = kInf;
  int best_violation_iteration = 0;

  auto finish = [&](IpmOutcome::Kind kind, const std::string& message) {
    outcome.kind = kind;
    outcome.message = message;
    outcome.x = it.w.head(n);
    outcome.multipliers = p.row_scale.cwiseProduct(it.y) / p.objective_scale;
    outcome.lower_bound_multipliers = it.z_lower.head(n) / p.objective_scale;
    outcome.upper_bound_multipliers = it.z_upper.head(n) / p.objective_scale;
    // A fixed variable's multiplier is its reduced gradient (make_parameter).
    p.objectiveGradient(it.w, it.gradient);
    Eigen::VectorXd full = p.objective_scale * p.gradient_x;
    const SparsityPattern& pattern = problem.jacobianStructure();
    for (int e = 0; e < pattern.size(); ++e) {
      const auto u = static_cast<std::size_t>(e);
      full[pattern.cols[u]] += p.jacobian_values[e] * it.y[pattern.rows[u]];
    }
    for (int i = 0; i < n; ++i) {
      if (!p.fixed[static_cast<std::size_t>(i)]) continue;
      outcome.lower_bound_multipliers[i] = std::max(full[i], 0.0) / p.objective_scale;
      outcome.upper_bound_multipliers[i] = std::max(-full[i], 0.0) / p.objective_scale;
    }
    return outcome;
  };

  for (int iteration = 0;; ++iteration) {
    outcome.iterations = iteration;
    double primal_error = 0.0;
    const double error = optimalityError(it, 0.0, &primal_error);
    if (!std::isfinite(error)) return finish(IpmOutcome::Kind::kError, "non-finite optimality error");
    // Besides WB06's test, the duality gap sum z (w - w_bound) must be small
    // relative to f: it bounds how far f is above the optimum of a convex
    // problem, and with ~14 N bounds a complementarity of tol each would
    // leave the objective off by ~1e-6 relative.
    if (error <= tol && unscaledViolation(it) <= settings.options.constraint_violation_tolerance &&
        dualityGap(it) <= tol * std::max(1.0, std::abs(it.objective))) {
      return finish(IpmOutcome::Kind::kOptimal, "converged: scaled error " + std::to_string(error) +
                                                    (restorations > 0 ? ", " + std::to_string(restorations) +
                                                                            " restoration phases"
                                                                      : std::string{}));
    }
    if (iteration >= settings.options.max_iterations) {
      return finish(IpmOutcome::Kind::kIterationLimit, "iteration limit " + std::to_string(iteration));
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    if (elapsed > settings.options.max_cpu_time_s) return finish(IpmOutcome::Kind::kTimeLimit, "time limit");

    // Monotone barrier update (WB06 eq. 7), several decreases at once allowed.
    constexpr double kKappaEpsilon = 10.0, kKappaMu = 0.2, kThetaMu = 1.5;
    while (mu > mu_min && optimalityError(it, mu, nullptr) <= kKappaEpsilon * mu) {
      mu = std::max(mu_min, std::min(kKappaMu * mu, std::pow(mu, kThetaMu)));
      filter.clear();  // a new barrier problem (WB06 sec. 3.3)
    }
    const double tau = std::max(0.99, 1.0 - mu);

    // ---- Newton step on the barrier problem (WB06 eq. 13 with z eliminated) ----
    p.evaluateHessian(it.w, it.y);
    slacks(p, it.w, to_lower, to_upper);
    for (int i = 0; i < nw; ++i) {
      const auto u = static_cast<std::size_t>(i);
      sigma[i] = (p.has_lower[u] ? it.z_lower[i] / to_lower[i] : 0.0) +
                 (p.has_upper[u] ? it.z_upper[i] / to_upper[i] : 0.0);
      barrier_gradient[i] = it.gradient[i] - (p.has_lower[u] ? mu / to_lower[i] : 0.0) +
                            (p.has_upper[u] ? mu / to_upper[i] : 0.0) + boundDamping(p, i, mu);
      if (p.fixed[u]) barrier_gradient[i] = 0.0;
    }
    rhs.head(nw) = -(barrier_gradient + it.jty);
    rhs.tail(m) = -it.c;

    // Inertia correction (WB06 sec. 3.1, Alg. IC).
    double delta_w = 0.0;
    FactorStatus status = kkt.factorize(p, sigma, delta_w, delta_c);
    if (status != FactorStatus::kOk) {
      delta_w = delta_w_last == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last / 3.0);
      for (;;) {
        status = kkt.factorize(p, sigma, delta_w, delta_c);
        if (status == FactorStatus::kOk) break;
        delta_w *= delta_w_last == 0.0 ? 100.0 : 8.0;
        if (delta_w > 1e40) return finish(IpmOutcome::Kind::kError, "KKT matrix could not be corrected");
      }
      delta_w_last = delta_w;
    }
    kkt.solve(rhs, sol);
    if (!sol.allFinite()) return finish(IpmOutcome::Kind::kError, "non-finite Newton step");
    dw = sol.head(nw);
    dy = sol.tail(m);
    for (int i = 0; i < nw; ++i) {
      const auto u = static_cast<std::size_t>(i);
      dzl[i] = p.has_lower[u] ? mu / to_lower[i] - it.z_lower[i] - it.z_lower[i] / to_lower[i] * dw[i] : 0.0;
      dzu[i] = p.has_upper[u] ? mu / to_upper[i] - it.z_upper[i] + it.z_upper[i] / to_upper[i] * dw[i] : 0.0;
    }
    // Fraction to the boundary on the distances and the bound multipliers.
    for (int i = 0; i < nw; ++i) {
      trial_lower[i] = dw[i];
      trial_upper[i] = -dw[i];
    }
    const double alpha_max = std::min(fractionToBoundary(to_lower, trial_lower, tau),
                                      fractionToBoundary(to_upper, trial_upper, tau));
    const double alpha_z = std::min(fractionToBoundary(it.z_lower, dzl, tau), fractionToBoundary(it.z_upper, dzu, tau));

    // ---- Filter line search (WB06 sec. 2.3, eqs. 18-22; no restoration) ----
    const double theta = it.c.lpNorm<1>();
    const double phi_now = barrierObjective(p, it.w, it.objective, mu);
    const double slope = barrier_gradient.dot(dw);
    if (theta_reference < 0.0) theta_reference = std::max(1.0, theta);
    const double theta_min = 1e-4 * theta_reference, theta_max = 1e4 * theta_reference;
    constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-5, kSwitchDelta = 1.0, kSPhi = 2.3, kSTheta = 1.1;
    bool f_type_step = false;
    // Acceptance of a trial point (theta_t, phi_t) at step length a.
    auto acceptable = [&](double theta_t, double phi_t, double a) {
      if (!std::isfinite(phi_t) || !(theta_t <= theta_max)) return false;
      for (const auto& [filter_theta, filter_phi] : filter) {
        if (theta_t >= filter_theta && phi_t >= filter_phi) return false;
      }
      f_type_step = slope < 0.0 && theta <= theta_min &&
                    a * std::pow(-slope, kSPhi) > kSwitchDelta * std::pow(theta, kSTheta);
      if (f_type_step) return phi_t <= phi_now + 1e-4 * a * slope;  // Armijo (WB06 eq. 20)
      return theta_t <= (1.0 - kGammaTheta) * theta || phi_t <= phi_now - kGammaPhi * theta;
    };
    double alpha = alpha_max;
    bool accepted = false;
    for (int trial = 0; trial < 60 && alpha > 1e-16; ++trial) {
      trial_w = it.w + alpha * dw;
      p.residual(trial_w, trial_c);
      double trial_phi = barrierObjective(p, trial_w, p.objective(trial_w), mu);
      if (!trial_c.allFinite()) trial_phi = kInf;
      if (acceptable(trial_c.lpNorm<1>(), trial_phi, alpha)) {
        accepted = true;
        break;
      }
      if (trial == 0 && trial_c.allFinite() && m > 0) {
        // Second-order correction (Nocedal-Wright 18.4): a least-norm step
        // back onto the linearized constraints at the trial point.
        soc_rhs.setZero();
        soc_rhs.tail(m) = -trial_c;
        kkt.solve(soc_rhs, soc_sol);
        step = alpha * dw + soc_sol.head(nw);
        for (int i = 0; i < nw; ++i) {
          trial_lower[i] = step[i];
          trial_upper[i] = -step[i];
        }
        if (std::min(fractionToBoundary(to_lower, trial_lower, tau), fractionToBoundary(to_upper, trial_upper, tau)) >=
            1.0) {
          trial_w = it.w + step;
          p.residual(trial_w, trial_c);
          double soc_phi = barrierObjective(p, trial_w, p.objective(trial_w), mu);
          if (!trial_c.allFinite()) soc_phi = kInf;
          if (acceptable(trial_c.lpNorm<1>(), soc_phi, alpha)) {
            accepted = true;
            break;
          }
        }
      }
      alpha *= 0.5;
    }
    // A step this short makes no progress either: count it as a failure.
    bool restored = false;
    if ((!accepted || alpha < 1e-8) && m > 0 && theta > 0.0) {
      // A cheap feasibility step before the restoration phase: the
      // least-norm Newton step on c alone (Gauss-Newton on ||c||^2 in the
      // metric of the barrier Hessian), accepted on a decrease of theta.
      // When it cannot decrease theta either, the restoration phase below
      // takes over.
      soc_rhs.setZero();
      soc_rhs.tail(m) = -it.c;
      kkt.solve(soc_rhs, soc_sol);
      step = soc_sol.head(nw);
      for (int i = 0; i < nw; ++i) {
        trial_lower[i] = step[i];
        trial_upper[i] = -step[i];
      }
      double a = std::min(fractionToBoundary(to_lower, trial_lower, tau), fractionToBoundary(to_upper, trial_upper, tau));
      for (; a > 1e-8; a *= 0.5) {
        trial_w = it.w + a * step;
        p.residual(trial_w, trial_c);
        if (trial_c.allFinite() && std::isfinite(p.objective(trial_w)) && trial_c.lpNorm<1>() <= (1.0 - 1e-4 * a) * theta) {
          restored = true;
          break;
        }
      }
      if (restored) {
        alpha = a;
        accepted = true;
        dy.setZero();
        filter.clear();
      }
    }
    // Three failures in a row with the rows violated: the restoration phase
    // (WB06 sec. 3.3, ipm_restoration.cpp) either finds a less violated
    // point to go on from or proves the rows locally infeasible.
    // So does a violation that has not fallen by 1 % in 25 iterations while
    // the accepted steps are tiny (alpha < 1e-4): on an infeasible problem
    // the filter keeps accepting ever shorter steps that barely move, and
    // no line search fails outright. (Slow but feasible progress near
    // active bounds keeps longer steps and does not trigger it.)
    const double violation_now = unscaledViolation(it);
    if (violation_now < 0.99 * best_violation) {
      best_violation = violation_now;
      best_violation_iteration = iteration;
    }
    // An iteration that was ever nearly feasible has found the feasible set:
    // no probe then.
    const bool violation_stalled = iteration - best_violation_iteration >= 25 && alpha < 1e-4 &&
                                   best_violation > std::sqrt(settings.options.constraint_violation_tolerance);
    const bool line_search_stuck = (!accepted || alpha < 1e-8) && failed_line_searches >= 2;
    if ((line_search_stuck || violation_stalled) && settings.allow_restoration && m > 0 &&
        violation_now > std::sqrt(settings.options.constraint_violation_tolerance)) {
      best_violation_iteration = iteration;
      if (restorations >= settings.max_restorations) {
        return finish(IpmOutcome::Kind::kError, "line search failed after " + std::to_string(restorations) +
                                                    " restoration phases (violation " +
                                                    std::to_string(unscaledViolation(it)) + ")");
      }
      ++restorations;
      IpmSettings inner = settings;
      inner.options.max_cpu_time_s = std::max(0.0, settings.options.max_cpu_time_s - std::chrono::duration<double>(
                                                                 std::chrono::steady_clock::now() - start_time)
                                                                 .count());
      const RestorationOutcome restored = restoreFeasibility(problem, p.row_scale, it.w.head(n), mu, inner);
      outcome.restoration_iterations += restored.iterations;
      if (restored.kind == RestorationOutcome::Kind::kLocallyInfeasible) {
        it.w.head(n) = restored.x;
        return finish(IpmOutcome::Kind::kInfeasible, restored.message);
      }
      // After a stall the restoration only probes for infeasibility: the
      // main iteration goes on from where it was. After a stuck line search
      // it restarts from the restored point, or there is nothing left to try.
      if (line_search_stuck && restored.kind == RestorationOutcome::Kind::kFailed) {
        return finish(IpmOutcome::Kind::kError, restored.message);
      }
      if (line_search_stuck) {
        // Restart the barrier problem at the restored point: slacks on the
        // rows' values, multipliers reset (the next Newton step re-estimates
        // y in full), bound multipliers at complementarity mu.
        it.w.head(n) = restored.x;
        problem.constraints(restored.x, p.g);
        for (int k = 0; k < m; ++k) {
          const int j = p.slack_of_row[static_cast<std::size_t>(k)];
          if (j < 0) continue;
          const auto u = static_cast<std::size_t>(j);
          it.w[j] = pushInside(p.row_scale[k] * p.g[k], p.w_lower[j], p.w_upper[j], p.has_lower[u], p.has_upper[u],
                               settings.options.warm_start_bound_push, false);
        }
        it.y.setZero();
        slacks(p, it.w, to_lower, to_upper);
        for (int i = 0; i < nw; ++i) {
          const auto u = static_cast<std::size_t>(i);
          it.z_lower[i] = p.has_lower[u] ? mu / to_lower[i] : 0.0;
          it.z_upper[i] = p.has_upper[u] ? mu / to_upper[i] : 0.0;
        }
        filter.clear();
        failed_line_searches = 0;
        evaluate(it);
        if (!std::isfinite(it.objective) || !it.c.allFinite()) {
          return finish(IpmOutcome::Kind::kError, "objective or constraints not finite after restoration");
        }
        continue;
      }
    }
    if (!accepted || alpha < 1e-8) {
      ++failed_line_searches;
      // Take the shortest tried step anyway rather than stop; ten such
      // steps in a row end the solve.
      trial_w = it.w + alpha * dw;
    }
    if (accepted && alpha >= 1e-8) failed_line_searches = 0;
    // Augment the filter after a step that was not of f-type (WB06 eq. 22).
    if (!accepted || !f_type_step) filter.emplace_back((1.0 - kGammaTheta) * theta, phi_now - kGammaPhi * theta);
    it.w = trial_w;
    it.y += alpha * dy;
    if (!restored) {
      it.z_lower += alpha_z * dzl;
      it.z_upper += alpha_z * dzu;
    }
    evaluate(it);
    if (!std::isfinite(it.objective) || !it.c.allFinite()) {
      return finish(IpmOutcome::Kind::kError, "objective or constraints became non-finite");
    }
    // Keep Sigma within a factor kappa_Sigma of mu X^-2 (WB06 eq. 16).
    constexpr double kKappaSigma = 1e10;
    slacks(p, it.w, to_lower, to_upper);
    for (int i = 0; i < nw; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (p.has_lower[u]) {
        it.z_lower[i] = std::clamp(it.z_lower[i], mu / (kKappaSigma * to_lower[i]), kKappaSigma * mu / to_lower[i]);
      }
      if (p.has_upper[u]) {
        it.z_upper[i] = std::clamp(it.z_upper[i], mu / (kKappaSigma * to_upper[i]), kKappaSigma * mu / to_upper[i]);
      }
    }
    if (failed_line_searches >= 10) {
      return finish(IpmOutcome::Kind::kError,
                    "line search cannot progress (violation " + std::to_string(unscaledViolation(it)) + ")");
    }
  }
}

}  // namespace catchopt::ipm
