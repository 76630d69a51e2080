catchopt_add_test(test_small_problems SOURCES test_small_problems.cpp LIBS catchopt::problems)
