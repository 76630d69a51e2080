catchopt_add_test(test_ipopt
  SOURCES test_ipopt_known_optima.cpp test_ipopt_solver.cpp
  LIBS catchopt::solver_ipopt catchopt::problems catchopt::test_support)

# The reference scenario end to end: scenario loading, the builder on the
# IRB 120, and the catchopt program's refusal of bad input.
catchopt_add_test(test_reference_scenario
  SOURCES test_reference_scenario.cpp
  LIBS catchopt::experiments catchopt::solver_ipopt catchopt::problems catchopt::core)
add_dependencies(test_reference_scenario catchopt)
