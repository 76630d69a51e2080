cmake_minimum_required(VERSION 3.25)
project(catchopt VERSION 0.1.0 LANGUAGES CXX)

# Release by default: every figure the toolkit reports (solve times, sweep
# throughput) is meant to be measured on an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(CATCHOPT_WERROR "Treat warnings in own code as errors" OFF)
option(CATCHOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CATCHOPT_BUILD_TESTS "Build the test suite" ON)
option(CATCHOPT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The Python module is off by default in the sanitizer build: an ASan-built
# extension inside Debian's (uninstrumented) python3 needs libasan preloaded
# and leak detection off, which would test little beyond the C++ tests that
# build runs already (docs/python.md).
if(CATCHOPT_SANITIZE)
  set(CATCHOPT_PYTHON_DEFAULT OFF)
else()
  set(CATCHOPT_PYTHON_DEFAULT ON)
endif()
option(CATCHOPT_BUILD_PYTHON "Build the Python module catchopt (python/, docs/python.md)" ${CATCHOPT_PYTHON_DEFAULT})
option(CATCHOPT_FUZZ "Build the libFuzzer targets of fuzz/ (clang; with ASan and UBSan)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CatchoptDependencies)
include(CatchoptWarnings)

add_subdirectory(core)
add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(control)
add_subdirectory(experiments)
add_subdirectory(cli)

# Fixtures shared by the tests and the benchmarks (catchopt::test_support).
if(CATCHOPT_BUILD_TESTS OR CATCHOPT_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
if(CATCHOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CATCHOPT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# After enable_testing(): python/ adds its pytest and install tests.
if(CATCHOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(CatchoptInstall)
if(CATCHOPT_FUZZ)
  add_subdirectory(fuzz)
endif()
