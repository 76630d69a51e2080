# The reachability backend: exact controllable / reachable sets of the
# discretized path-parameter problem, the feasibility oracle and the greedy
# time-optimal pass. No third-party solver: the stage LPs are two-variable
# projections done by Fourier-Motzkin elimination (see reachability_analysis.hpp).
add_library(catchopt_solver_reachability
  src/half_plane.cpp
  src/reachability_analysis.cpp
  src/reachability_validation.cpp
  src/time_optimal_profile.cpp
  src/reachability_solver.cpp)
add_library(catchopt::solver_reachability ALIAS catchopt_solver_reachability)
target_include_directories(catchopt_solver_reachability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_solver_reachability PUBLIC catchopt::solver_base)
catchopt_target_defaults(catchopt_solver_reachability)
catchopt_register_backend(reachability registerReachabilityBackend)
