# A user's own dense path table q(s) (irb120_samples.csv, columns s, q1..q6,
# made by make_irb120_samples.py), interpolated by the C2 spline through the
# samples (not-a-knot ends; error O(h^4) in q for a smooth table).
#   catchopt solve --config experiments/examples/irb120_samples.yaml --objective time
robot: irb120

path:
  kind: samples
  file: irb120_samples.csv

problem:
  N: 60
  b_init: 0
  b_end: 0
  t_catch: none
  objective: time
  torque_limits: peak
  velocity_limits: true   # the URDF's joint speed limits
  eliminate_acceleration: true  # a_i = (b_{i+1} - b_i) / (2 ds) exactly: no dynamics residual

solver: ipopt
ipopt:
  tol: 1e-10
  constr_viol_tol: 1e-10   # the verifier checks the dynamics to 1e-7
  mu_strategy: adaptive
