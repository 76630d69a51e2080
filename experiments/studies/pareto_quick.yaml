description: >
  The quick variant of pareto.yaml (catchopt reproduce --quick and the test
  suite): the reference scenario, holding limits, the safe discretization,
  9 weights and 5 epsilon constraints, ipm as the check.
pareto:
  scenarios: [../reference.yaml]
  torque_limits: [holding]
  discretizations: [safe]
  gamma_min: 1e-3
  gamma_max: 1e3
  gamma_count: 9
  epsilon_count: 5
  solver: conic
  check_solver: ipm   # Ipopt in the full study; ipm is faster and as independent of conic
  check_gammas: [1]
