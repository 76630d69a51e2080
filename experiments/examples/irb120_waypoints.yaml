# A waypoint path for the IRB 120: a reach from the home pose forward and up
# to a grasp pose through 5 configurations, time-parameterized from rest to
# rest. Solve it with
#   catchopt solve --config experiments/examples/irb120_waypoints.yaml --objective time
# The spline through the waypoints is C2 (docs/paths.md), its knots at the
# normalized chord length; every waypoint is inside the joint ranges and so is
# the spline between them (checked when the file is read).
robot: irb120             # robots/irb120/irb120.yaml

path:
  kind: waypoints
  waypoints:              # rad, one configuration per line, joints 1..6
    - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]        # home
    - [0.4, 0.2, 0.1, 0.0, -0.3, 0.0]       # turn towards the target
    - [0.7, 0.5, -0.1, 0.2, -0.6, 0.2]      # reach out
    - [0.9, 0.8, -0.3, 0.3, -0.8, 0.3]      # lower the wrist
    - [1.0, 1.0, -0.4, 0.3, -1.0, 0.4]      # grasp pose

problem:
  N: 60
  b_init: 0               # starts at rest
  b_end: 0                # and stops at the last waypoint
  t_catch: none           # no time limit
  objective: time         # time | energy | time-energy
  torque_limits: peak
  velocity_limits: true   # the URDF's joint speed limits
  eliminate_acceleration: true  # a_i = (b_{i+1} - b_i) / (2 ds) exactly: no dynamics residual

solver: ipopt
ipopt:
  tol: 1e-10
  constr_viol_tol: 1e-10   # the verifier checks the dynamics to 1e-7
  mu_strategy: adaptive
