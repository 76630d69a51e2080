if(TARGET catchopt::solver_ipm)
  catchopt_add_benchmark(bench_ipm
    SOURCES bench_ipm.cpp
    LIBS catchopt::problems catchopt::solver_ipm catchopt::solver_ipopt catchopt::experiments catchopt::core catchopt::test_support)
endif()
