sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    b_init: [.nan]
