sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    b_init: {range: [0, 1, 1e-300]}
