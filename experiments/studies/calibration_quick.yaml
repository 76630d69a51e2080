description: >
  The quick variant of calibration.yaml (catchopt reproduce --quick and the
  test suite): the holding set on the defaults only.
calibration:
  scenario: ../report_ball.yaml
  torque_limits: [holding]
  problems: [defaults]
  target_duration: 0.376
  solver: reachability
  check_solver: conic
  duration_tolerance: 1e-7
  ladder: [-3, 6]
  feasibility_grids: [15, 50]
  feasibility_b_init: [1e-6, 10]
