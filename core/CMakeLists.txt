# catchopt::core: the robot and everything that needs no optimizer: robot
# model (URDF), rigid-body and path dynamics, geometric paths, inverse
# kinematics, ball flight and observations, the catch point, the simulated
# plant, and the plain RobotDescription struct (robots/<name>/<name>.yaml is
# read by experiments). The bottom layer: depends on Eigen and urdfdom (with
# TinyXML, urdfdom's own XML parser) only.
file(GLOB_RECURSE CATCHOPT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(catchopt_core ${CATCHOPT_CORE_SOURCES})
add_library(catchopt::core ALIAS catchopt_core)
target_include_directories(catchopt_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# TinyXML for the strict number check of urdf_numbers.cpp.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# dladdr (robots_folder.cpp) is in libdl on older C libraries.
target_link_libraries(catchopt_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML ${CMAKE_DL_LIBS})
# The shipped robots are found at run time, relative to the program or
# library (robots_folder.hpp), never through a path fixed here: the build
# tree gets the copy an installed prefix has, BUILD/share/catchopt/robots.
add_custom_target(catchopt_robots ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/robots ${PROJECT_BINARY_DIR}/share/catchopt/robots
  COMMENT "Copying robots/ to share/catchopt/robots")
add_dependencies(catchopt_core catchopt_robots)
catchopt_target_defaults(catchopt_core)
