if(TARGET catchopt::solver_conic)
  catchopt_add_test(test_conic SOURCES test_conic_cones.cpp test_conic_view.cpp test_conic_solver.cpp
    LIBS catchopt::solver_conic catchopt::solver_ipopt catchopt::solver_ipm catchopt::solver_reachability
         catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
  # The cone algebra is tested through the backend's private interface.
  target_include_directories(test_conic PRIVATE ${PROJECT_SOURCE_DIR}/solvers/conic/src)
endif()
