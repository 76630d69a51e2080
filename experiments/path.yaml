# Path config for `catchopt path --config experiments/path.yaml --kind cubic|quartic|smooth`.
# Joint vectors in rad, IRB 120 joint order. Every key is checked (unknown keys are errors).
robot: irb120                              # robots/irb120/irb120.yaml
path:
  type: cubic                              # Hermite cubic (core CubicPath)
  q_init: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # start configuration, q(0)
  q_catch: [0.0, 1.0486, -0.1952, 0.0, -1.3381, 0.0]  # q(1): catch of the report's ball (catchopt catch-point --ball-pos 2,0,0 --ball-vel -3.15,0,2.86)
  dq_start: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0] # q'(0)
  dq_end: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # q'(1)
  quartic:                                 # regenerated from the cubic at s_now towards q_catch_new
    s_now: 0.3
    q_catch_new: [0.05, 1.0, -0.15, 0.0, -1.3, 0.05]
    num_samples: 50                        # grid of the least-squares fit
  smooth:                                  # path-smoothing NLP, returned as a natural C2 spline
    num_points: 50
    weight_gravity: 0.01                   # ~(20 N m)^2 of gravity weighs like ~2 rad^2 of path
    weight_velocity: 1.0
    weight_acceleration: 0.001
    solver: ceres
