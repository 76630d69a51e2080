sweep:
  scenario: ../../../../experiments/reference.yaml
  parameters:
    robot.x: [1]
