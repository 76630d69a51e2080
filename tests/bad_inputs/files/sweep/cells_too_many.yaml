sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    N: {range: [10, 1000, 1]}
    b_init: {linspace: [0, 1, 100000]}
