catchopt_add_test(test_ceres_solver SOURCES test_ceres_solver.cpp LIBS catchopt::solver_ceres catchopt::core catchopt::test_support)
