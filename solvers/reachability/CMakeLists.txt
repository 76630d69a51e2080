# The reachability backend: exact controllable / reachable sets of the
# discretized path-parameter problem, the feasibility oracle and the greedy
# time-optimal pass. No third-party solver: the stage LPs are two-variable
# projections done by Fourier-Motzkin elimination (see reachability_analysis.hpp).
catchopt_add_backend(reachability REGISTER registerReachabilityBackend
  SOURCES src/half_plane.cpp src/reachability_analysis.cpp src/reachability_validation.cpp src/time_optimal_profile.cpp src/relinearized_profile.cpp src/reachability_solver.cpp
          src/failure_cause.cpp)
