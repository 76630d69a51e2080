# A robot of one's own: the 3-joint planar example arm (robots/planar3/)
# along a cubic joint path, rest-to-rest-ish, with its URDF's joint speed
# limits on. Solve it with
#   catchopt solve --config experiments/examples/planar3_cubic.yaml --objective time
robot: ../../robots/planar3/planar3.yaml   # relative to this file

path:
  kind: cubic
  q_init: [0.3, -0.5, 0.2]     # rad
  q_catch: [-0.6, 0.8, 0.9]    # rad
  tangent_factors: [0.5, 1.5]  # q'(0) = 0.5 d, q'(1) = 1.5 d, d = q_catch - q_init

problem:
  N: 50
  b_init: 1.0             # s'(0)^2 [1/s^2]
  b_end: 0                # stops at the end of the path
  t_catch: 1.5            # s, the energy objective's time budget
  objective: time         # time | energy | time-energy
  torque_limits: peak     # the URDF's effort limits (this robot has no holding set)
  velocity_limits: true   # the URDF's joint speed limits

solver: ipopt
ipopt:
  tol: 1e-8
  mu_strategy: adaptive
