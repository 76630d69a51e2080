catchopt_add_test(test_planning_cli SOURCES test_planning_cli.cpp LIBS catchopt::core nlohmann_json::nlohmann_json)
add_dependencies(test_planning_cli catchopt)
