description: >
  100 random catchable throws (experiments/random_catch.yaml with
  ball.random_seed 1..100): how often the time constraint T <= T_catch is
  active for the energy-optimal problem (the report: usually inactive), and
  time-optimal against energy-optimal duration and energy, for both
  torque-limit sets.
sweep:
  scenario: random_catch.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
    solver: [ipopt]
    ball.random_seed: {range: [1, 100, 1]}
