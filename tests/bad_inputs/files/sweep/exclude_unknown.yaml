sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    N: [10]
  exclude:
    - {M: 3}
