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
catchopt_add_test(test_config_cli SOURCES test_config_cli.cpp)
add_dependencies(test_config_cli catchopt)
catchopt_add_test(test_cli_trajectory SOURCES test_cli_trajectory.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_trajectory catchopt)

# Every command marked in docs/cli.md (<!-- run: ... -->, scripts/make_cli_docs.py)
# still runs with the exit status the document shows; timings are not compared.
add_test(NAME cli_docs_examples
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/make_cli_docs.py --check --root ${PROJECT_SOURCE_DIR}
                 --catchopt $<TARGET_FILE:catchopt>)
set_tests_properties(cli_docs_examples PROPERTIES TIMEOUT 600)
catchopt_add_test(test_cli_robots SOURCES test_cli_robots.cpp)
add_dependencies(test_cli_robots catchopt)
catchopt_add_test(test_cli_discretization SOURCES test_cli_discretization.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_discretization catchopt)
catchopt_add_test(test_speed_limits_cli SOURCES test_speed_limits_cli.cpp LIBS catchopt::experiments nlohmann_json::nlohmann_json)
add_dependencies(test_speed_limits_cli catchopt)
catchopt_add_test(test_cli_closed_loop_paths SOURCES test_cli_closed_loop_paths.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_closed_loop_paths catchopt)

# A sweep as a Slurm job array on a real one-node Slurm (scripts/slurm_local.sh):
# the merged shards equal an unsharded run. Needs root; CATCHOPT_SKIP_SLURM=1 skips.
add_test(NAME test_slurm_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_sweep.sh $<TARGET_FILE:catchopt> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The README's sweep, shard, merge, export and status lines, run as written
# (in a temporary copy of the files they read and write).
add_test(NAME test_readme_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_sweep.sh $<TARGET_FILE:catchopt> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_readme_sweep PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
