# libFuzzer targets (CATCHOPT_FUZZ=ON, clang only; built in a folder of their
# own, see .ci/run and docs/fuzzing.md). Each feeds arbitrary bytes to one
# reader: a refused input must be an InputError (a one-line message, exit 2);
# any other exception, a crash, a leak, undefined behaviour or a hang is a
# finding. The seed corpora are the shipped files and tests/bad_inputs/.
set(CATCHOPT_FUZZ_TARGETS fuzz_urdf fuzz_scenario_yaml fuzz_sweep_yaml fuzz_vector_argument)
foreach(name IN LISTS CATCHOPT_FUZZ_TARGETS)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  catchopt_target_defaults(${name})
endforeach()
target_link_libraries(fuzz_urdf PRIVATE catchopt::core)
target_link_libraries(fuzz_scenario_yaml PRIVATE catchopt::experiments catchopt::core)
target_link_libraries(fuzz_sweep_yaml PRIVATE catchopt::experiments catchopt::core)
# The CLI's vector parser is one source file of the program.
target_sources(fuzz_vector_argument PRIVATE ${PROJECT_SOURCE_DIR}/cli/vector_arguments.cpp)
target_include_directories(fuzz_vector_argument PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(fuzz_vector_argument PRIVATE catchopt::core)
