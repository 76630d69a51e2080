description: >
  The quick variant of experiments/sensitivity_noise.yaml: two noise levels, two seeds.
sweep:
  scenario: ../sensitivity_noise.yaml
  combine: product
  parameters:
    loop.moving_catch_point.noise_std: [0.001, 0.02]
    loop.moving_catch_point.seed: [1, 2]
