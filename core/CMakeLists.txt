# catchopt::core: robot model (URDF), rigid-body and path dynamics, geometric
# paths, ball flight and the closed loop. Depends on Eigen and urdfdom only
# (and Ceres for the drag-aware ball estimator).
file(GLOB_RECURSE CATCHOPT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_core ${CATCHOPT_CORE_SOURCES})
add_library(catchopt::core ALIAS catchopt_core)
target_include_directories(catchopt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# TinyXML (urdfdom's own XML parser) for the strict number check of urdf_numbers.cpp.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
target_link_libraries(catchopt_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML Ceres::ceres)
# defaultRobotPath() points at the shipped robot descriptions in the source tree.
target_compile_definitions(catchopt_core PRIVATE CATCHOPT_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../problems/robots")
catchopt_target_defaults(catchopt_core)
