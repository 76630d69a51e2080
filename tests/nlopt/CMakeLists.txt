catchopt_add_test(test_nlopt_solver SOURCES test_nlopt_solver.cpp LIBS catchopt::solver_nlopt catchopt::core)
target_include_directories(test_nlopt_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cross_backend)
