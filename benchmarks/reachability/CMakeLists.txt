if(TARGET catchopt::solver_ipopt)
  catchopt_add_benchmark(bench_reachability
    SOURCES bench_reachability.cpp
    LIBS catchopt::solver_reachability catchopt::solver_ipopt catchopt::problems catchopt::core)
  target_include_directories(bench_reachability PRIVATE ${PROJECT_SOURCE_DIR}/tests/reachability)
endif()
