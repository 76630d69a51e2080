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
  N: 50
  b_init: 2.5
  b_end: 0
  t_catch: ball
  objective: energy
  torque_limits: peak

solver: ipopt
ipopt:
  tol: 1e-8
  mu_strategy: adaptive
