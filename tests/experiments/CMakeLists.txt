catchopt_add_test(test_experiments_sweep
  SOURCES test_sweep_spec.cpp test_result_store.cpp test_sweep_runner.cpp test_yaml_reader.cpp test_scenario_overrides.cpp test_scenario_ball.cpp test_sweep_tables.cpp
  LIBS catchopt::experiments SQLite::SQLite3)
