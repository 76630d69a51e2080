# `cmake --install BUILD --prefix PREFIX`: the libraries, their public
# headers, the CMake package (find_package(catchopt) giving catchopt::catchopt
# and one target per module: catchopt::core, catchopt::problems,
# catchopt::solver_base, catchopt::solver_<backend>, catchopt::solvers,
# catchopt::control, catchopt::experiments, catchopt::reproduce), the
# catchopt program and the robots (PREFIX/share/catchopt/robots, where
# robots_folder.hpp looks at run time). The Python module installs itself
# (python/CMakeLists.txt). docs/python.md describes the layout.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(CATCHOPT_BACKEND_NAMES GLOBAL PROPERTY CATCHOPT_BACKEND_NAMES)
set(CATCHOPT_MODULES core problems solver_base)
foreach(backend IN LISTS CATCHOPT_BACKEND_NAMES)
  list(APPEND CATCHOPT_MODULES solver_${backend})
endforeach()
list(APPEND CATCHOPT_MODULES solvers control experiments reproduce)

# catchopt::catchopt: every module, what a consumer links to use the toolkit.
add_library(catchopt_all INTERFACE)
add_library(catchopt::catchopt ALIAS catchopt_all)
set(CATCHOPT_LIBRARY_TARGETS catchopt_all)
foreach(module IN LISTS CATCHOPT_MODULES)
  set_target_properties(catchopt_${module} PROPERTIES EXPORT_NAME ${module})
  target_link_libraries(catchopt_all INTERFACE catchopt_${module})
  list(APPEND CATCHOPT_LIBRARY_TARGETS catchopt_${module})
endforeach()
set_target_properties(catchopt_all PROPERTIES EXPORT_NAME catchopt)
# Each library links the warning flags privately; a static library's
# private links are exported as link-only ($<LINK_ONLY:...>), so the target
# is exported too and consumers are not compiled with its flags.
set_target_properties(catchopt_warnings PROPERTIES EXPORT_NAME warnings)
list(APPEND CATCHOPT_LIBRARY_TARGETS catchopt_warnings)

install(TARGETS ${CATCHOPT_LIBRARY_TARGETS} EXPORT catchoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS catchopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every module's include/ folder holds only public headers (catchopt/<module>/...).
file(GLOB CATCHOPT_INCLUDE_DIRS LIST_DIRECTORIES true
     ${PROJECT_SOURCE_DIR}/*/include ${PROJECT_SOURCE_DIR}/solvers/*/include ${PROJECT_SOURCE_DIR}/experiments/*/include)
list(FILTER CATCHOPT_INCLUDE_DIRS EXCLUDE REGEX "/tests/")
foreach(dir IN LISTS CATCHOPT_INCLUDE_DIRS)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/catchopt/robots)

set(CATCHOPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/catchopt)
install(EXPORT catchoptTargets NAMESPACE catchopt:: DESTINATION ${CATCHOPT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/catchoptConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/catchoptConfig.cmake INSTALL_DESTINATION ${CATCHOPT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/catchoptConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/catchoptConfig.cmake ${PROJECT_BINARY_DIR}/catchoptConfigVersion.cmake
        DESTINATION ${CATCHOPT_CMAKE_DIR})
