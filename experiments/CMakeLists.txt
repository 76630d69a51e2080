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
                                           PRIVATE catchopt::solver_reachability yaml-cpp SQLite::SQLite3 OpenSSL::Crypto ZLIB::ZLIB)
catchopt_target_defaults(catchopt_experiments)
target_compile_definitions(catchopt_experiments PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The revision every stored result names comes from the build (written at
# build time into a generated source), never from running git at run time:
# an installed program has no source tree, and a tree edited after the build
# would be misreported.
set(CATCHOPT_REVISION_FILE ${CMAKE_CURRENT_BINARY_DIR}/build_revision.cpp)
add_custom_target(catchopt_build_revision
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CATCHOPT_REVISION_FILE}
                          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/BuildRevision.cmake
                  BYPRODUCTS ${CATCHOPT_REVISION_FILE}
                  COMMENT "Recording the source revision")
target_sources(catchopt_experiments PRIVATE ${CATCHOPT_REVISION_FILE})
add_dependencies(catchopt_experiments catchopt_build_revision)

# catchopt::reproduce (catchopt reproduce): the report's findings re-created,
# a library of its own inside the experiments layer (it links experiments).
add_subdirectory(reproduce)
