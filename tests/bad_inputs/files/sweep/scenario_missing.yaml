sweep:
  scenario: nosuch.yaml
  parameters:
    N: [10]
