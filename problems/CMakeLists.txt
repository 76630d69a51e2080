# catchopt::problems: the solver-agnostic problem layer (NonlinearProgram),
# the path-parameter problems, path smoothing, the verifier and the result
# types. Depends on core and Eigen only; no backend, no file format.
file(GLOB_RECURSE CATCHOPT_PROBLEMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_problems ${CATCHOPT_PROBLEMS_SOURCES})
add_library(catchopt::problems ALIAS catchopt_problems)
target_include_directories(catchopt_problems PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(catchopt_problems PUBLIC catchopt::core Eigen3::Eigen)
catchopt_target_defaults(catchopt_problems)
