catchopt_add_benchmark(bench_core SOURCES bench_core.cpp LIBS catchopt::core)
