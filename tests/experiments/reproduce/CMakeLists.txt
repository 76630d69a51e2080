# `catchopt reproduce --quick` end to end (runs the built program), and the
# library's handling of bad input and of a failing finding. The quick run
# takes minutes under the sanitizers on a loaded machine: a generous timeout.
catchopt_add_test(test_reproduce SOURCES test_reproduce.cpp
                  LIBS catchopt::reproduce catchopt::experiments
                  TIMEOUT 3000)
add_dependencies(test_reproduce catchopt)

# The studies beyond the report, their quick variants (seconds): path choice
# against energy and the sensitivity of the energy-optimal catch.
catchopt_add_test(test_reproduce_studies SOURCES test_studies.cpp
                  LIBS catchopt::reproduce catchopt::experiments
                  TIMEOUT 900)
