sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters: {}
