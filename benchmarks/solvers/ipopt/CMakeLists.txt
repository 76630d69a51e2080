catchopt_add_benchmark(bench_path_parameter
  SOURCES bench_path_parameter.cpp
  LIBS catchopt::problems catchopt::solver_ipopt catchopt::experiments catchopt::core catchopt::test_support)
