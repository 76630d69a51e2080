# One folder of tests per module or backend; each folder's CMakeLists.txt calls
# catchopt_add_test(). Test data paths come from CATCHOPT_SOURCE_DIR.
include(GoogleTest)

function(catchopt_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CATCHOPT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catchopt_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB CATCHOPT_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS CATCHOPT_TEST_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
