# A path file for `catchopt path --config experiments/path.yaml`: a robot and
# one `path:` section (any kind, docs/paths.md). Joint vectors in rad, IRB 120
# joint order. Every key is checked (unknown keys are errors).
#
# This one is the report's regenerated quartic: the arm leaves the cubic rest
# to rest path from q_init to q_catch_previous (the catch of the report's ball,
# catchopt catch-point --ball-pos 2,0,0 --ball-vel -3.15,0,2.86) at s_now, when
# the catch point has moved to q_catch, and ends there at rest.
robot: irb120                              # robots/irb120/irb120.yaml
path:
  kind: quartic
  q_init: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # start configuration, q(0) of the cubic
  q_catch_previous: [0.0, 1.0486, -0.1952, 0.0, -1.3381, 0.0]  # the cubic's end
  dq_start: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0] # the cubic's q'(0)
  dq_end: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # the cubic's q'(1)
  s_now: 0.3                               # where the quartic leaves the cubic
  q_catch: [0.05, 1.0, -0.15, 0.0, -1.3, 0.05]  # the moved catch point, q(1) of the quartic
  num_samples: 50                          # grid of the least-squares fit
