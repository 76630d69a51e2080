description: closed-loop runs of catchopt reproduce
sweep:
  scenario: /work/main/experiments/closed_loop.yaml
  parameters:
    job: [n15_ts4, n30_ts4, n15_ts1, n30_ts1, binit_2.5, binit_3, moving, time_optimal, backend_conic, backend_ipm, backend_ipopt, backend_ceres, backend_nlopt]
