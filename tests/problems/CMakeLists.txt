catchopt_add_test(test_path_parameter_problems
  SOURCES test_derivatives.cpp test_problem_layout.cpp test_verifier.cpp
  LIBS catchopt::problems catchopt::test_support)
