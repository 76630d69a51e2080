# Hand-made data only: the analysis, the projection and the known optima.
catchopt_add_test(test_reachability_analysis
  SOURCES test_reachability_analysis.cpp test_interval_projection.cpp
  LIBS catchopt::solver_reachability catchopt::core catchopt::test_support)
# The internal projection (src/half_plane.hpp) is tested against brute force.
target_include_directories(test_reachability_analysis PRIVATE ${PROJECT_SOURCE_DIR}/solvers/reachability/src)

# The backend on the IRB 120 reference problems, against Ipopt and the verifier.
if(TARGET catchopt::solver_ipopt)
  catchopt_add_test(test_reachability_solver
    SOURCES test_reachability_solver.cpp
    LIBS catchopt::solver_reachability catchopt::solver_ipopt catchopt::problems catchopt::core
         catchopt::test_support)
endif()

# A constraint kind defined in the test, honoured by the NLP, the verifier and the analysis.
if(TARGET catchopt::solver_ipm)
  catchopt_add_test(test_constraint_extension
    SOURCES test_constraint_extension.cpp
    LIBS catchopt::solver_reachability catchopt::solver_ipm catchopt::problems catchopt::core catchopt::test_support)
endif()

# The cause of a failed solve (failure_cause.hpp) on hand-made infeasible IRB 120 problems.
catchopt_add_test(test_failure_cause
  SOURCES test_failure_cause.cpp
  LIBS catchopt::solver_reachability catchopt::problems catchopt::core catchopt::test_support)
