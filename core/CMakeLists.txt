# catchopt::core: the robot and everything that needs no optimizer: robot
# model (URDF), rigid-body and path dynamics, geometric paths, inverse
# kinematics, ball flight and observations, the catch point, the simulated
# plant, and the plain RobotDescription struct (robots/<name>/<name>.yaml is
# read by experiments). The bottom layer: depends on Eigen and urdfdom (with
# TinyXML, urdfdom's own XML parser) only.
file(GLOB_RECURSE CATCHOPT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_core ${CATCHOPT_CORE_SOURCES})
add_library(catchopt::core ALIAS catchopt_core)
target_include_directories(catchopt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# TinyXML for the strict number check of urdf_numbers.cpp.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
target_link_libraries(catchopt_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML)
# defaultRobotPath() and defaultRobotDescriptionPath() point at the shipped
# robots (robots/ of the source tree).
target_compile_definitions(catchopt_core PRIVATE CATCHOPT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
catchopt_target_defaults(catchopt_core)
