catchopt_add_test(test_cli_dynamics
  SOURCES test_cli_dynamics.cpp
  LIBS catchopt::core nlohmann_json::nlohmann_json)
# The tests run the program itself.
add_dependencies(test_cli_dynamics catchopt)
