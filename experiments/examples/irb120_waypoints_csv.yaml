# The waypoint path of irb120_waypoints.yaml read from a CSV file (relative
# to this file), with the knots given explicitly instead of the chord length
# and the arm leaving the home pose along a given tangent dq/ds.
#   catchopt solve --config experiments/examples/irb120_waypoints_csv.yaml --objective energy
robot: irb120

path:
  kind: waypoints
  file: irb120_waypoints.csv
  s: [0.0, 0.25, 0.5, 0.75, 1.0]
  dq_start: [1.6, 0.8, 0.4, 0.0, -1.2, 0.0]   # rad per unit s, the first chord times 4
  # dq_end left out: natural end (q'' = 0)

problem:
  N: 60
  b_init: 0
  b_end: 0
  t_catch: 2.0            # s: the energy optimum may take up to 2 s
  objective: energy
  torque_limits: peak
  velocity_limits: true   # the URDF's joint speed limits
  eliminate_acceleration: true  # a_i = (b_{i+1} - b_i) / (2 ds) exactly: no dynamics residual

solver: ipopt
ipopt:
  tol: 1e-10
  constr_viol_tol: 1e-10   # the verifier checks the dynamics to 1e-7
  mu_strategy: adaptive
