# The bad-input table test: every case of cases.txt against the built
# program, each under a 20 s limit and, outside sanitizer builds (whose
# shadow memory needs terabytes of address space), a 1 GB address-space limit.
set(CATCHOPT_BAD_INPUT_FLAGS "")
if(CATCHOPT_SANITIZE)
  set(CATCHOPT_BAD_INPUT_FLAGS --no-memory-limit)
endif()
add_test(NAME bad_inputs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.py $<TARGET_FILE:catchopt>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt ${CATCHOPT_BAD_INPUT_FLAGS})
set_tests_properties(bad_inputs PROPERTIES TIMEOUT 900)
