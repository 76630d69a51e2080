# Planning: estimator update, catch point, closed-form IK, quartic
# regeneration, and the path-smoothing problem per backend and N.
catchopt_add_benchmark(bench_planning
  SOURCES bench_planning.cpp
  LIBS catchopt::control catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
