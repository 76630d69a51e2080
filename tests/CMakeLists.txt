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

# The folders nest as the modules do (tests/solvers/<backend>,
# tests/experiments/reproduce): each folder adds its own subfolders with
# catchopt_add_subdirectories() (tests/support/CMakeLists.txt). tests/support
# itself is added by the top-level CMakeLists.txt: the benchmarks use it too.
catchopt_add_subdirectories()
