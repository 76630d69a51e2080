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
    solver: [ipopt, nlopt, ceres, reachability, ipm]
    N: [15, 30, 50]
    b_init: {logspace: [1e-4, 10, 6]}
  exclude:
    - {solver: reachability, objective: energy}
