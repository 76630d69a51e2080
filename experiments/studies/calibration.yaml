description: >
  A calibrated reading of the report (results/calibration): the single scale
  alpha on our holding and, separately, our peak torque set for which the
  time-optimal duration on the report's ball path, T_catch left out, is the
  report's 0.376 s; then, alpha fixed, the report's other numbers predicted:
  the energy-optimal duration and energy (T_catch free), the time optimum's
  energy, and the exact feasibility verdicts at N = 15 and 50 and for
  b_init = 1e-6 and 10 (T_catch the ball's flight time). On the defaults and
  on the report's problem.
calibration:
  scenario: ../report_ball.yaml
  torque_limits: [holding, peak]
  problems: [defaults, report]
  target_duration: 0.376        # s, the report's time optimum
  solver: reachability          # T(alpha): the exact time optimum of the discrete problem
  check_solver: conic           # the re-solve at alpha and the energy optimum
  duration_tolerance: 1e-7      # s
  ladder: [-6, 10]              # alpha = 2^k brackets the root
  curve_points: 25              # T(alpha) over [alpha / 2, 4 alpha] for the plot
  feasibility_grids: [15, 50]
  feasibility_b_init: [1e-6, 10]
