if(TARGET catchopt::solver_ipm)
  catchopt_add_test(test_ipm SOURCES test_ipm_small.cpp test_ipm_path.cpp test_ipm_restoration.cpp test_ipm_session.cpp
    LIBS catchopt::solver_ipm catchopt::solver_ipopt catchopt::problems catchopt::experiments catchopt::core catchopt::test_support)
  # The restoration phase is tested through the backend's private interface.
  target_include_directories(test_ipm PRIVATE ${PROJECT_SOURCE_DIR}/solvers/ipm/src)
endif()
