sweep:
  scenario: not_yaml_scenario.txt
  parameters:
    N: [10]
