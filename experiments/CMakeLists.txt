# catchopt::experiments: everything that reads or writes files around a solve:
# robot description files (robots/<name>/<name>.yaml), YAML scenario configs
# and the closed-loop configuration, the verified solve of a scenario and its
# JSON output (scenario_run.hpp, result_output.hpp; used by the solve and
# sweep commands and by reproduce), sweeps and their storage. Depends on
# control and every layer below it, and on yaml-cpp, nlohmann_json and SQLite.
file(GLOB_RECURSE CATCHOPT_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_experiments ${CATCHOPT_EXPERIMENTS_SOURCES})
add_library(catchopt::experiments ALIAS catchopt_experiments)
target_include_directories(catchopt_experiments PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(catchopt_experiments PUBLIC catchopt::core catchopt::problems catchopt::solvers catchopt::control
                                                  nlohmann_json::nlohmann_json
                                           PRIVATE catchopt::solver_reachability yaml-cpp SQLite::SQLite3)
catchopt_target_defaults(catchopt_experiments)
target_compile_definitions(catchopt_experiments PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# catchopt::reproduce (catchopt reproduce): the report's findings re-created,
# a library of its own inside the experiments layer (it links experiments).
add_subdirectory(reproduce)
