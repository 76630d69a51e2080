# catchopt reproduce, the report's path-smoothing heuristic ("Path
# Generation"): the same rest-to-catch motion smoothed with two weightings.
# Read strictly by the reproduce library (experiments/reproduce/src/
# reproduce_path_smoothing.cpp); the weights are those of
# PathSmoothingSettings (problems/path_smoothing.hpp).
robot: ""                                  # URDF; "" = the shipped IRB 120
q_init: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]     # rad, as experiments/reference.yaml
q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]  # rad, as experiments/reference.yaml
num_points: 50
solver: ceres
large_gravity:                             # gravity dominates: w_g ~ 1 weighs (1 N m)^2 like 1 rad^2
  weight_gravity: 1.0
  weight_velocity: 1.0
  weight_acceleration: 0.001
large_smoothness:                          # path length and curvature dominate (w_g 100 times smaller)
  weight_gravity: 0.01
  weight_velocity: 1.0
  weight_acceleration: 0.1
