# A random catchable throw, drawn from ball.random_seed (see
# experiments/src/scenario_ball.cpp for the distribution); the sweep
# experiments/random_catch_points.yaml varies the seed.
robot: irb120

ball:
  random_seed: 1

path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]
  tangent_factors: [0.5, 1.5]

problem:
  discretization: midpoint  # the report's midpoint collocation
  friction: coulomb         # the report's model (no viscous friction in the optimizer)
  N: 50
  b_init: 2.5
  b_end: 0
  t_catch: ball
  objective: energy
  torque_limits: peak
  velocity_limits: false  # the report's torque-only problem

solver: ipopt
ipopt:
  tol: 1e-8
  mu_strategy: adaptive
