catchopt_add_test(test_ipopt
  SOURCES test_ipopt_known_optima.cpp test_ipopt_solver.cpp
  LIBS catchopt::solver_ipopt catchopt::problems)
