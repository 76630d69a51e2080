# Planning: ball flight and estimation, catch point, inverse kinematics,
# quartic and spline paths (core), and the path-smoothing problem.
catchopt_add_test(test_planning_core
  SOURCES test_ball.cpp test_catch_point.cpp test_inverse_kinematics.cpp test_paths.cpp
  LIBS catchopt::core)
catchopt_add_test(test_path_smoothing
  SOURCES test_path_smoothing.cpp
  LIBS catchopt::problems catchopt::solvers catchopt::core)
