catchopt_add_test(test_cli_dynamics
  SOURCES test_cli_dynamics.cpp
  LIBS catchopt::core nlohmann_json::nlohmann_json)
catchopt_add_test(test_cli_solvers
  SOURCES test_cli_solvers.cpp
  LIBS nlohmann_json::nlohmann_json)
# The tests run the program itself.
add_dependencies(test_cli_dynamics catchopt)
add_dependencies(test_cli_solvers catchopt)
catchopt_add_test(test_planning_cli SOURCES test_planning_cli.cpp LIBS catchopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_planning_cli catchopt)
catchopt_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS catchopt::experiments)
add_dependencies(test_sweep_cli catchopt)
catchopt_add_test(test_speed_limits_cli SOURCES test_speed_limits_cli.cpp LIBS catchopt::experiments nlohmann_json::nlohmann_json)
add_dependencies(test_speed_limits_cli catchopt)
