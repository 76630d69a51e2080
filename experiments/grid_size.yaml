description: >
  Grid size: feasibility, objective, duration T, normalized energy E and
  solve time against the number of grid points N, per backend and
  objective, on the reference path (experiments/reference.yaml). NLopt's
  SLSQP runs up to N = 50 only (dense linear algebra).
sweep:
  scenario: reference.yaml
  parameters:
    # These four give the report's torque-only problem (torque limits at
    # interval midpoints only, no joint speed limits, Coulomb friction only,
    # no rotor inertia), on which results/grid_size was made; without them the
    # sweep solves the defaults (docs/formulation.md).
    velocity_limits: [false]
    discretization: [midpoint]
    friction: [coulomb]
    armature: [none]
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability, ipm, conic, reduced]
    N: [5, 10, 15, 20, 30, 40, 50, 75, 100, 150, 200]
  exclude:
    - {solver: reachability, objective: energy}
    # SLSQP works on dense matrices (O(n^3) per iteration): beyond N = 50 a
    # single solve takes minutes (docs/backends.md).
    - {solver: nlopt, N: 75}
    - {solver: nlopt, N: 100}
    - {solver: nlopt, N: 150}
    - {solver: nlopt, N: 200}
