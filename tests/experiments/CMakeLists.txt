catchopt_add_test(test_experiments_sweep
  SOURCES test_sweep_spec.cpp test_result_store.cpp test_sweep_runner.cpp test_cell_identity.cpp test_yaml_reader.cpp test_scenario_overrides.cpp test_scenario_ball.cpp test_sweep_tables.cpp test_cell_profiles.cpp
          test_config.cpp test_catch_statistics.cpp
          test_robot_description.cpp
  LIBS catchopt::experiments catchopt::test_support SQLite::SQLite3)

# The 3-joint planar example arm (robots/planar3, experiments/examples/planar3_cubic.yaml).
catchopt_add_test(test_planar3_example SOURCES test_planar3_example.cpp
  LIBS catchopt::experiments catchopt::test_support)

# `catchopt reproduce` (experiments/reproduce).
catchopt_add_subdirectories()

# The trajectory of a solved scenario against the torque limits (ipopt).
catchopt_add_test(test_scenario_trajectory
  SOURCES test_scenario_trajectory.cpp
  LIBS catchopt::experiments catchopt::test_support)

# The path section of the configuration and the examples of
# experiments/examples/ (solved with Ipopt through the registry).
catchopt_add_test(test_experiments_paths
  SOURCES test_path_config.cpp
  LIBS catchopt::experiments catchopt::test_support)

# Cold iterations of the conic backend on the 100 random throws of
# experiments/random_catch_points.yaml (N = 50, energy and time).
if(TARGET catchopt::solver_conic)
  catchopt_add_test(test_random_throw_iterations
    SOURCES test_random_throw_iterations.cpp
    LIBS catchopt::experiments catchopt::solver_reduced catchopt::solver_conic catchopt::solvers catchopt::problems
         catchopt::core)
endif()
# The studies beyond the report (experiments/studies/): root finder, the
# quick Pareto front and the quick calibration (seconds).
catchopt_add_test(test_experiment_studies
  SOURCES test_studies.cpp
  LIBS catchopt::experiments catchopt::test_support)

# The catch study of variants on the same throws (catch_study_variants.hpp):
# the paired tests on hand-made records, bad study files, a resumed run
# against the uninterrupted one (4 closed loops, seconds), the command's exit 2.
catchopt_add_test(test_catch_study_variants
  SOURCES test_catch_study_variants.cpp
  LIBS catchopt::experiments SQLite::SQLite3)
add_dependencies(test_catch_study_variants catchopt)
