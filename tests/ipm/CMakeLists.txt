if(TARGET catchopt::solver_ipm)
  catchopt_add_test(test_ipm SOURCES test_ipm_small.cpp test_ipm_path.cpp test_ipm_restoration.cpp test_ipm_session.cpp
    LIBS catchopt::solver_ipm catchopt::solver_ipopt catchopt::problems catchopt::experiments catchopt::core)
endif()
