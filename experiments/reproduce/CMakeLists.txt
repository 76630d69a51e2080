# catchopt::reproduce: re-creates the report's findings on our model and
# writes REPORT.md beside the tables, plots and databases that back it. Part
# of the experiments layer: depends on experiments, control and below.
file(GLOB CATCHOPT_REPRODUCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_reproduce ${CATCHOPT_REPRODUCE_SOURCES})
add_library(catchopt::reproduce ALIAS catchopt_reproduce)
target_include_directories(catchopt_reproduce PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(catchopt_reproduce PUBLIC catchopt::core
                                         PRIVATE catchopt::experiments catchopt::control
                                                 catchopt::problems catchopt::solvers catchopt::solver_reachability
                                                 nlohmann_json::nlohmann_json)
catchopt_target_defaults(catchopt_reproduce)
target_compile_definitions(catchopt_reproduce PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      CATCHOPT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(CATCHOPT_SANITIZE)
  # REPORT.md says so: timings of a sanitizer build are not comparable.
  target_compile_definitions(catchopt_reproduce PRIVATE CATCHOPT_SANITIZED=1)
endif()
