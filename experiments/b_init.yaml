description: >
  b_init sensitivity: feasibility and objective against the initial squared
  path speed b_init = s'(0)^2 over [1e-6, 1e4], log-spaced, per backend, on
  the reference path at N = 30. Every cell also carries the reachability
  oracle's exact feasible interval of b_init for its grid.
sweep:
  scenario: reference.yaml
  parameters:
    # These four give the report's torque-only problem (torque limits at
    # interval midpoints only, no joint speed limits, Coulomb friction only,
    # no rotor inertia), on which results/b_init was made; without them the
    # sweep solves the defaults (docs/formulation.md).
    velocity_limits: [false]
    discretization: [midpoint]
    friction: [coulomb]
    armature: [none]
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability]
    N: [30]
    b_init: {logspace: [1e-6, 1e4, 21]}
  exclude:
    - {solver: reachability, objective: energy}
