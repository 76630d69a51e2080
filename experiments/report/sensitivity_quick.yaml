description: >
  The quick variant of experiments/sensitivity.yaml (catchopt reproduce
  --quick, and the test suite): the report's ball; nominal, +0 % written
  out, link 3's mass and joint 2's torque limit at -10 % and +10 %.
sweep:
  scenario: ../sensitivity.yaml
  combine: product
  parameters:
    ball:
      - "{position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}"
    # the plant (the simulated robot) against the controller's model: nominal,
    # +0 % written out, then one factor at a time at -10 % and +10 %
    loop.plant:
      - "{}"
      - "{link_mass_scales: [1, 1, 1, 1, 1, 1], torque_limit_scales: [1, 1, 1, 1, 1, 1], viscous_friction_scale: 1, coulomb_friction_scale: 1}"
      - "{link_mass_scales: [1, 1, 0.9, 1, 1, 1]}"
      - "{link_mass_scales: [1, 1, 1.1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 0.9, 1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 1.1, 1, 1, 1, 1]}"
