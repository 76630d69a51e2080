if(TARGET catchopt::solver_reduced)
  catchopt_add_test(test_reduced SOURCES test_reduced_solver.cpp
    LIBS catchopt::solver_reduced catchopt::solver_conic catchopt::solver_ipopt catchopt::solver_ipm
         catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
  # The interval terms are tested through the backend's private interface.
  target_include_directories(test_reduced PRIVATE ${PROJECT_SOURCE_DIR}/solvers/reduced/src)
endif()
if(TARGET catchopt::solver_reduced)
  # Counts every heap allocation of its program: a binary of its own.
  catchopt_add_test(test_reduced_allocations SOURCES test_reduced_allocations.cpp
    LIBS catchopt::solver_reduced catchopt::solvers catchopt::problems catchopt::core catchopt::test_support
         catchopt::test_allocation_counter)
endif()
