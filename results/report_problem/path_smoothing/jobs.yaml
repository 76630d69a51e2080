description: path smoothing of catchopt reproduce
sweep:
  scenario: /work/main/experiments/report/path_smoothing.yaml
  parameters:
    job: [large_gravity, large_smoothness]
