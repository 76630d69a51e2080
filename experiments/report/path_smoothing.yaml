# catchopt reproduce, the report's path-smoothing heuristic ("Path
# Generation"): the same rest-to-catch motion smoothed with two weightings,
# the two cells of the sweep below (in this order: large_gravity,
# large_smoothness). Read by the reproduce library
# (experiments/reproduce/src/reproduce_path_smoothing.cpp); the weights are
# those of PathSmoothingSettings (problems/path_smoothing.hpp).
robot: irb120
path:
  kind: smooth
  q_init: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]     # rad, as experiments/reference.yaml
  q_catch: [0.5, 0.6, -0.3, 0.3, -0.5, 0.2]  # rad, as experiments/reference.yaml
  num_points: 50
  solver: ceres
  weight_velocity: 1.0
sweep:
  combine: zip
  parameters:
    # large_gravity: gravity dominates, w_g ~ 1 weighs (1 N m)^2 like 1 rad^2;
    # large_smoothness: path length and curvature dominate (w_g 100 times smaller).
    path.weight_gravity: [1.0, 0.01]
    path.weight_acceleration: [0.001, 0.1]
