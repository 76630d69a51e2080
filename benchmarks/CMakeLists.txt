# Google Benchmark programs, one per module. Run them on a Release build:
#   build/benchmarks/bench_<module> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
function(catchopt_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catchopt_target_defaults(${name})
endfunction()

file(GLOB CATCHOPT_BENCHMARK_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS CATCHOPT_BENCHMARK_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
