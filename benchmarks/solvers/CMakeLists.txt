# Every registered backend on the same problems.
catchopt_add_benchmark(bench_backends SOURCES bench_backends.cpp LIBS catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)

# One folder per backend.
catchopt_add_subdirectories()
