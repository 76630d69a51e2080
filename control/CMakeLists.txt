# catchopt::control: the online shrinking-horizon closed loop (path-parameter
# estimation, torque interpolation, termination operation, the loop itself)
# and the ball trajectory estimator that feeds its moving catch point (the
# drag-aware fit is a Ceres least-squares problem). Depends on core, problems
# and solvers, and on Ceres; it reads no files: experiments reads the
# closed-loop configuration (catch_simulation_config.hpp) into its structs.
file(GLOB CATCHOPT_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_control ${CATCHOPT_CONTROL_SOURCES})
add_library(catchopt::control ALIAS catchopt_control)
target_include_directories(catchopt_control PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(catchopt_control PUBLIC catchopt::core catchopt::problems catchopt::solvers
                                       PRIVATE catchopt::solver_reachability Ceres::ceres nlohmann_json::nlohmann_json)
catchopt_target_defaults(catchopt_control)
