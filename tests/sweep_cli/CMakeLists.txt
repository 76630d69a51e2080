catchopt_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS catchopt::experiments)
add_dependencies(test_sweep_cli catchopt)
