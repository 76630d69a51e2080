# Planning: ball flight and estimation, catch point, inverse kinematics,
# quartic and spline paths, and the path-smoothing problem. The ball
# estimator lives in control (its drag fit needs Ceres).
catchopt_add_test(test_planning_core
  SOURCES test_ball.cpp test_catch_point.cpp test_inverse_kinematics.cpp test_paths.cpp
  LIBS catchopt::control catchopt::core catchopt::test_support)
catchopt_add_test(test_path_smoothing
  SOURCES test_path_smoothing.cpp
  LIBS catchopt::problems catchopt::solvers catchopt::core)
