catchopt_add_test(test_path_parameter_problems
  SOURCES test_derivatives.cpp test_problem_layout.cpp test_verifier.cpp test_speed_bound.cpp
          test_path_parameter_builder.cpp
  LIBS catchopt::problems catchopt::test_support)
# Own program: it replaces malloc to count allocations in update() and the evaluations.
catchopt_add_test(test_problem_update
  SOURCES test_problem_update.cpp
  LIBS catchopt::problems catchopt::core catchopt::test_support catchopt::test_allocation_counter)
# The path-smoothing problem.
catchopt_add_test(test_path_smoothing
  SOURCES test_path_smoothing.cpp
  LIBS catchopt::problems catchopt::solvers catchopt::core)
# The trajectory resampled in time.
catchopt_add_test(test_time_trajectory
  SOURCES test_time_trajectory.cpp
  LIBS catchopt::problems catchopt::core catchopt::test_support)
