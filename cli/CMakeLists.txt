# The command-line program. Every subcommand is one file command_<name>.cpp
# that registers itself (see command.hpp), so adding a command touches no
# other file.

# One verified solve of a scenario and its JSON output: shared by the solve
# and sweep commands and by the reproduce library, so it is a library of its
# own rather than part of the program.
add_library(catchopt_scenario_run scenario_run.cpp result_output.cpp)
add_library(catchopt::scenario_run ALIAS catchopt_scenario_run)
target_include_directories(catchopt_scenario_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catchopt_scenario_run PUBLIC catchopt::problems catchopt::solvers catchopt::experiments
                                                   nlohmann_json::nlohmann_json
                                            PRIVATE catchopt::core catchopt::solver_reachability)
catchopt_target_defaults(catchopt_scenario_run)

file(GLOB CATCHOPT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CATCHOPT_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario_run.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/result_output.cpp)
add_executable(catchopt ${CATCHOPT_CLI_SOURCES})
target_link_libraries(catchopt PRIVATE catchopt::core catchopt::problems catchopt::solvers catchopt::experiments catchopt::control
                                       catchopt::solver_reachability catchopt::scenario_run catchopt::reproduce
                                       CLI11::CLI11 nlohmann_json::nlohmann_json)
catchopt_target_defaults(catchopt)
