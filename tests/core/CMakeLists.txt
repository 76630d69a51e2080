catchopt_add_test(test_core_dynamics
  SOURCES test_urdf.cpp test_urdf_structure.cpp test_checked_output.cpp test_dynamics.cpp test_kinematics.cpp test_path_dynamics.cpp test_enum_text.cpp test_armature.cpp
  LIBS catchopt::core catchopt::test_support)
# Own program: it replaces the global operator new to count allocations.
catchopt_add_test(test_core_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS catchopt::core catchopt::test_support catchopt::test_allocation_counter)

# Ball flight, catch point, inverse kinematics, quartic and spline paths. The
# ball estimator lives in control (its drag fit needs Ceres).
catchopt_add_test(test_planning_core
  SOURCES test_ball.cpp test_catch_point.cpp test_inverse_kinematics.cpp test_paths.cpp test_tool_frame.cpp test_knot_spline_paths.cpp test_throw_generator.cpp
  LIBS catchopt::control catchopt::core catchopt::test_support)
