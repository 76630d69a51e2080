# The report's ball: thrown from (2, 0, 0) m with (-3.15, 0, 2.86) m/s
# towards the IRB 120 at rest at q = 0. The catch point comes from the
# report's heuristic (workspace entry, linearization, nearest point to the
# flange) and q_catch from the closed-form inverse kinematics; T_catch is
# the flight time to the catch point.
robot: irb120

ball:
  position: [2, 0, 0]
  velocity: [-3.15, 0, 2.86]

path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]
  tangent_factors: [0.5, 1.5]   # as in reference.yaml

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
nlopt:
  algorithm: slsqp
