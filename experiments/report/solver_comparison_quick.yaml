description: >
  catchopt reproduce --quick, the solver comparison on fewer instances than
  experiments/solver_comparison.yaml (N = 15 only, b_init = 0.01, 1, 10):
  every backend, time- and energy-optimal, both torque-limit sets.
sweep:
  scenario: ../reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt, nlopt, ceres, reachability, ipm]
    N: [15]
    b_init: [0.01, 1, 10]
  exclude:
    - {solver: reachability, objective: energy}
