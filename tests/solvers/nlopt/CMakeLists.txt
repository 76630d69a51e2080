catchopt_add_test(test_nlopt_solver SOURCES test_nlopt_solver.cpp LIBS catchopt::solver_nlopt catchopt::core catchopt::test_support)
