if(TARGET catchopt::solver_conic)
  catchopt_add_benchmark(bench_conic
    SOURCES bench_conic.cpp
    LIBS catchopt::problems catchopt::solvers catchopt::core catchopt::test_support)
endif()
