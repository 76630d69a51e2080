description: >
  catchopt reproduce --quick, the time constraint's activity: the first 30
  of experiments/random_catch_points.yaml's 100 seeded random throws, each
  solved energy-optimal by Ipopt with T_catch = the ball's flight time, for
  both torque-limit sets (the full run uses all 100 and both objectives).
sweep:
  scenario: ../random_catch.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [energy]
    solver: [ipopt]
    ball.random_seed: {range: [1, 30, 1]}
