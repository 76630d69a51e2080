description: >
  The time-energy Pareto front (results/pareto): T against E of the optima
  between the time optimum and the energy optimum (T_catch free) on the
  reference scenario and the report's ball, by weighted sums min T + gamma E
  over log-spaced gamma and by the epsilon constraint min E s.t. T <= T_catch
  over T_catch between the two optima; both torque-limit sets, both
  discretizations. Every point by the conic backend; Ipopt re-solves the
  ends and three weights.
pareto:
  scenarios: [../reference.yaml, ../report_ball.yaml]
  torque_limits: [peak, holding]
  discretizations: [safe, midpoint]
  gamma_min: 1e-4
  gamma_max: 1e4
  gamma_count: 33
  epsilon_count: 15
  solver: conic
  check_solver: ipopt
  check_gammas: [0.01, 1, 100]
