catchopt_add_test(test_ceres_solver SOURCES test_ceres_solver.cpp LIBS catchopt::solver_ceres catchopt::core)
target_include_directories(test_ceres_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cross_backend)
