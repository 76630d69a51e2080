description: >
  The solver comparison: every backend on the same instances (grid size,
  b_init and torque-limit set varied on the reference path), summarized per
  backend and objective by success rate, shifted geometric mean of the
  solve time, objective gap to the best backend, largest constraint
  violation and verdicts contradicted by the exact reachability oracle.
sweep:
  scenario: reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability, ipm, conic, reduced]
    N: [15, 30, 50]
    b_init: {logspace: [1e-4, 10, 6]}
  exclude:
    - {solver: reachability, objective: energy}
    # NLopt's SLSQP is dense: with the safe discretization's rows (16 per
    # joint and interval with viscous friction) and the sequential convex
    # steps a cell takes about 5 s at N = 15 and over a minute at N = 30.
    - {solver: nlopt, N: 30}
    - {solver: nlopt, N: 50}
    # Ceres's augmented Lagrangian needs thousands of LM steps on the
    # time-optimal problem (bang-bang): on the default problem a cell takes
    # about 16 s at N = 15 and two minutes at N = 30.
    - {solver: ceres, objective: time, N: 30}
    - {solver: ceres, objective: time, N: 50}
