# One folder of tests per module (tests/solvers/<backend> per backend), mirroring
# the library layout; each folder's CMakeLists.txt calls
# catchopt_add_test(). Test data paths come from CATCHOPT_SOURCE_DIR; shared
# fixtures come from catchopt::test_support (tests/support).
include(GoogleTest)

# TIMEOUT (seconds, default 600) applies to each test of the executable.
function(catchopt_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CATCHOPT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catchopt_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()

# Adds every subfolder of the calling folder that has a CMakeLists.txt, so the
# folders nest as the modules do (tests/solvers/<backend>, tests/experiments/reproduce).
# tests/support (catchopt::test_support) is added by the top-level CMakeLists.txt:
# the benchmarks use it too.
function(catchopt_add_test_subdirectories)
  file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(REMOVE_ITEM dirs ${PROJECT_SOURCE_DIR}/tests/support)
  foreach(dir IN LISTS dirs)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()

catchopt_add_test_subdirectories()
