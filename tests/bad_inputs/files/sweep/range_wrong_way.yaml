sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    b_init: {range: [1, 0, 0.1]}
