if(TARGET catchopt::solver_conic)
  catchopt_add_test(test_conic SOURCES test_conic_cones.cpp test_conic_view.cpp test_conic_solver.cpp
    LIBS catchopt::solver_conic catchopt::solver_ipopt catchopt::solver_ipm catchopt::solver_reachability
         catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
  # The cone algebra is tested through the backend's private interface.
  target_include_directories(test_conic PRIVATE ${PROJECT_SOURCE_DIR}/solvers/conic/src)
endif()
if(TARGET catchopt::solver_conic)
  # Counts every heap allocation of its program: a binary of its own.
  catchopt_add_test(test_conic_allocations SOURCES test_conic_allocations.cpp
    LIBS catchopt::solver_conic catchopt::solvers catchopt::problems catchopt::core catchopt::test_support
         catchopt::test_allocation_counter)
endif()
