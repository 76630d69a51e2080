# The backend registry and the tests run over every registered backend.
catchopt_add_test(test_small_problems SOURCES test_small_problems.cpp LIBS catchopt::problems catchopt::test_support)
catchopt_add_test(test_cross_backend SOURCES test_cross_backend.cpp LIBS catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
catchopt_add_test(test_solver_registry SOURCES test_solver_registry.cpp LIBS catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)

# Joint speed limits on the whole motion, through the backends.
catchopt_add_test(test_speed_limits SOURCES test_speed_limits.cpp LIBS catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)

# One folder per backend.
catchopt_add_subdirectories()

# The safe discretization against the midpoint collocation, on the reference
# scenario and random paths, with several backends.
catchopt_add_test(test_safe_discretization SOURCES test_safe_discretization.cpp
  LIBS catchopt::experiments catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)

# Viscous friction: the linear bound, the sequential convex programme.
catchopt_add_test(test_viscous_friction SOURCES test_viscous_friction.cpp
  LIBS catchopt::experiments catchopt::solver_reachability catchopt::solvers catchopt::problems catchopt::core catchopt::test_support)
