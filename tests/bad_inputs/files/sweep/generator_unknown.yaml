sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    b_init: {spiral: [0, 1, 3]}
