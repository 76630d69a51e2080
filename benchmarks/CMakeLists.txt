# Google Benchmark programs, one folder per module (benchmarks/solvers/<backend>
# per backend). Run them on a Release build, e.g.
#   build/benchmarks/solvers/ipm/bench_ipm --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
function(catchopt_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE CATCHOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catchopt_target_defaults(${name})
endfunction()

# The folders nest as the modules do (benchmarks/solvers/<backend>): each
# folder adds its own subfolders (catchopt_add_subdirectories, tests/support).
catchopt_add_subdirectories()
