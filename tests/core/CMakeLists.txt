catchopt_add_test(test_core_dynamics
  SOURCES test_urdf.cpp
  LIBS catchopt::core)
