sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    N: [10, 20]
    b_init: [1]
  combine: zip
