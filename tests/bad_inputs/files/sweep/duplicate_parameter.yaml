sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    N: [10]
    N: [20]
