description: >
  catchopt reproduce, time- against energy-optimal motion (the report's
  table, 0.376 s / 0.8216 against 0.575 s / 0.5589): the reference scenario
  solved by Ipopt for both objectives and both torque-limit sets.
sweep:
  scenario: ../reference.yaml
  parameters:
    torque_limits: [peak, holding]
    objective: [time, energy]
