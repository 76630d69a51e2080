description: >
  Grid size: feasibility, objective, duration T, normalized energy E and
  solve time against the number of grid points N, per backend and
  objective, on the reference path (experiments/reference.yaml). NLopt's
  SLSQP runs up to N = 50 only (dense linear algebra).
sweep:
  scenario: reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability, ipm]
    N: [5, 10, 15, 20, 30, 40, 50, 75, 100, 150, 200]
  exclude:
    - {solver: reachability, objective: energy}
    # SLSQP works on dense matrices (O(n^3) per iteration): beyond N = 50 a
    # single solve takes minutes (docs/backends.md).
    - {solver: nlopt, N: 75}
    - {solver: nlopt, N: 100}
    - {solver: nlopt, N: 150}
    - {solver: nlopt, N: 200}
