sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    objective: ['[unclosed', time]
