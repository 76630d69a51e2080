sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    N: [10]
  combine: cross
