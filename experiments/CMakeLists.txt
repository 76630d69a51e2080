# catchopt::experiments: YAML scenario configs, sweeps and their storage.
file(GLOB_RECURSE CATCHOPT_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_experiments ${CATCHOPT_EXPERIMENTS_SOURCES})
add_library(catchopt::experiments ALIAS catchopt_experiments)
target_include_directories(catchopt_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(catchopt_experiments PUBLIC catchopt::core catchopt::problems catchopt::solvers
                                           PRIVATE yaml-cpp nlohmann_json::nlohmann_json SQLite::SQLite3)
catchopt_target_defaults(catchopt_experiments)
target_compile_definitions(catchopt_experiments PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# catchopt::reproduce (catchopt reproduce): the report's findings re-created.
# A library of its own because it also needs the closed loop (control links
# experiments, so experiments cannot link control).
add_subdirectory(reproduce)
