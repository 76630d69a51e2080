# The Python package catchopt (docs/python.md): the extension _catchopt
# (pybind11, src/) and the pure-Python part (catchopt/). In the build tree it
# is importable with PYTHONPATH=BUILD/python; `cmake --install` puts it in
# PREFIX/${CATCHOPT_PYTHON_INSTALL_DIR} (Debian's python3 looks in
# lib/python3/dist-packages of /usr and /usr/local).
# Debian's python3 (the one python3-numpy and python3-pandas are for), not
# whichever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(CATCHOPT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Folder under the install prefix for the Python package catchopt")

# NO_EXTRAS: no link-time optimisation of the whole module (minutes of link
# time on two cores for no measurable gain: the work is in the libraries).
pybind11_add_module(catchopt_python MODULE NO_EXTRAS
  src/module.cpp src/bind_robot.cpp src/bind_paths.cpp src/bind_scenario.cpp src/bind_solve.cpp src/bind_simulate.cpp)
set_target_properties(catchopt_python PROPERTIES OUTPUT_NAME _catchopt
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/catchopt)
target_link_libraries(catchopt_python PRIVATE catchopt::core catchopt::problems catchopt::solvers catchopt::control
                                              catchopt::experiments nlohmann_json::nlohmann_json)
catchopt_target_defaults(catchopt_python)

# The pure-Python files beside the extension, copied at build time.
file(GLOB CATCHOPT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catchopt/*.py)
set(CATCHOPT_PYTHON_COPIES "")
foreach(source IN LISTS CATCHOPT_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  set(copy ${PROJECT_BINARY_DIR}/python/catchopt/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy} DEPENDS ${source})
  list(APPEND CATCHOPT_PYTHON_COPIES ${copy})
endforeach()
add_custom_target(catchopt_python_files ALL DEPENDS ${CATCHOPT_PYTHON_COPIES})
add_dependencies(catchopt_python catchopt_python_files)

install(TARGETS catchopt_python LIBRARY DESTINATION ${CATCHOPT_PYTHON_INSTALL_DIR}/catchopt)
install(FILES ${CATCHOPT_PYTHON_SOURCES} DESTINATION ${CATCHOPT_PYTHON_INSTALL_DIR}/catchopt)

if(CATCHOPT_BUILD_TESTS)
  # pytest against the build tree's module and program: one ctest entry per
  # file so that ctest -j runs them side by side.
  set(CATCHOPT_PYTHON_TEST_ENV
      PYTHONPATH=${PROJECT_BINARY_DIR}/python CATCHOPT_PROGRAM=$<TARGET_FILE:catchopt>
      CATCHOPT_SOURCE_DIR=${PROJECT_SOURCE_DIR} MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1)
  file(GLOB CATCHOPT_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS CATCHOPT_PYTEST_FILES)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT "${CATCHOPT_PYTHON_TEST_ENV}" TIMEOUT 900)
  endforeach()
  # cmake --install into a temporary prefix, a consumer project built with
  # find_package(catchopt), and the installed module imported from a clean
  # environment (tests/install_test.sh).
  add_test(NAME python.install_and_consume
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CATCHOPT_PYTHON_INSTALL_DIR})
  set_tests_properties(python.install_and_consume PROPERTIES TIMEOUT 900)
endif()
