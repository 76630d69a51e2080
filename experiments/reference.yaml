# The reference scenario: the report's rest-to-catch motion of the IRB 120
# along a cubic joint path, solved as one path-parameter NLP.
robot: irb120             # robots/irb120/irb120.yaml (and its irb120.urdf)

path:
  kind: cubic
  q_init: [0, 0, 0, 0, 0, 0]                 # rad
  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]  # rad
  # The four conditions per joint: q(0) = q_init, q(1) = q_catch,
  # q'(0) = 0.5 d, q'(1) = 1.5 d with d = q_catch - q_init. Then
  # q'(s) = d (0.5 + s) never vanishes (the path speed s' stays observable
  # from the joint speeds everywhere) and q'' = d: a curved path, unlike
  # q'(0) = q'(1) = d, which is the straight line. The small tangent at the
  # start keeps the joint speeds that b_init implies moderate
  # (|qd(0)| = 0.5 |d| sqrt(b_init) <= 0.48 rad/s).
  tangent_factors: [0.5, 1.5]

problem:
  N: 50                   # the report's online grid
  s_begin: 0
  b_init: 2.5             # s'(0)^2 [1/s^2]; the report's value
  b_end: 0                # the arm stops at the catch point
  t_catch: 0.6            # s
  objective: energy       # time | energy | time-energy
  gamma: 1
  torque_limits: peak     # peak (URDF effort) | holding (tight set) | [6 numbers]
  sqrt_device: speed_variables
  eliminate_acceleration: false

solver: ipopt

# One section per backend, applied through Solver::setOption.
ipopt:
  tol: 1e-8
  mu_strategy: adaptive
nlopt:
  algorithm: slsqp
ceres: {}
reachability: {}
