if(TARGET catchopt::solver_ipopt)
  catchopt_add_benchmark(bench_reachability
    SOURCES bench_reachability.cpp
    LIBS catchopt::solver_reachability catchopt::solver_ipopt catchopt::problems catchopt::core
         catchopt::test_support)
endif()
