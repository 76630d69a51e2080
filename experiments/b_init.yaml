description: >
  b_init sensitivity: feasibility and objective against the initial squared
  path speed b_init = s'(0)^2 over [1e-6, 1e4], log-spaced, per backend, on
  the reference path at N = 30. Every cell also carries the reachability
  oracle's exact feasible interval of b_init for its grid.
sweep:
  scenario: reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability]
    N: [30]
    b_init: {logspace: [1e-6, 1e4, 21]}
  exclude:
    - {solver: reachability, objective: energy}
