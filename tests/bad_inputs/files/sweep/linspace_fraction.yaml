sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    b_init: {linspace: [0, 1, 2.5]}
