# The command-line program, the top of the library graph: argument handling
# only, on experiments (scenarios, the scenario run, sweeps, the closed-loop
# configuration), reproduce and the layers below. Every subcommand is one
# file command_<name>.cpp that registers itself (see command.hpp), so adding a
# command touches no other file.
file(GLOB CATCHOPT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(catchopt ${CATCHOPT_CLI_SOURCES})
target_link_libraries(catchopt PRIVATE catchopt::core catchopt::problems catchopt::solvers catchopt::experiments catchopt::control
                                       catchopt::solver_reachability catchopt::reproduce
                                       CLI11::CLI11 nlohmann_json::nlohmann_json)
catchopt_target_defaults(catchopt)
