# The plant simulation (core/plant) and the closed loop (control/).
catchopt_add_test(test_control
  SOURCES test_plant.cpp test_path_estimator.cpp test_interpolation_termination.cpp test_closed_loop.cpp test_closed_loop_paths.cpp test_delay_catchability.cpp test_feasibility_in_operation.cpp test_closed_loop_targets.cpp
  LIBS catchopt::experiments catchopt::control catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
# Its own program: it replaces malloc to count every allocation.
catchopt_add_test(test_controller_no_allocation SOURCES test_controller_no_allocation.cpp
  LIBS catchopt::experiments catchopt::control catchopt::solvers catchopt::problems catchopt::core catchopt::test_support catchopt::test_allocation_counter)
