# Cost of one closed-loop controller step (estimate + solve + interpolation)
# per backend and grid size, and of the path-parameter estimators.
catchopt_add_benchmark(bench_control
  SOURCES bench_control.cpp
  LIBS catchopt::experiments catchopt::control catchopt::solvers catchopt::problems catchopt::core
       catchopt::test_support)
