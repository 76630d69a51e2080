catchopt_add_benchmark(bench_backends SOURCES bench_backends.cpp LIBS catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
