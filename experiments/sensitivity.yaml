description: >
  Sensitivity of the energy-optimal catch (beyond the report, which names
  model-plant mismatch as a reason for its online feedback): the closed
  loop of experiments/closed_loop.yaml under the toolkit's defaults (reduced
  backend, N = 15, Ts = 4 ms, speed limits, safe discretization, viscous
  friction in the optimizer) catches the report's ball and 10 seeded random
  throws while the simulated robot differs from the controller's model by
  -10 % and +10 % in one factor at a time: each link's mass (with its
  rotational inertia; and every link's at once, beside them), the viscous and the Coulomb friction coefficients,
  each drive's peak torque. The figures are the plant's normalized thermal
  energy E (the applied torque over the URDF's limits, squared, integrated)
  and whether the ball is caught. Run by `catchopt reproduce --only
  sensitivity` (results/sensitivity, scripts/make_study_results.sh), with
  experiments/sensitivity_noise.yaml for the ball estimator's noise.
robot: irb120
path:
  kind: cubic
  q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]     # as experiments/closed_loop.yaml: at rest
  tangent_factors: [1, 1]                    # the loop's cubic: the chord at both ends
problem:                                     # every solve of the loop; the defaults otherwise
  N: 15                                      # (speed limits, safe discretization, viscous friction)
  objective: energy
  t_catch: ball
  torque_limits: peak
ball:
  position: [2.0, 0.0, 0.0]                  # the report's ball
  velocity: [-3.15, 0.0, 2.86]
loop:
  sample_time: 0.004
  termination_tolerance: 0.25                # as experiments/closed_loop.yaml
  time_after_catch: 0.2
  catch_radius: 0.02
  rest_speed: 0.1
  plant: {}                                  # the controller's own model (each cell sets it)
solver: reduced                              # interior point in b alone, tridiagonal Newton matrix (docs/backends.md)
reduced:
  conic_fallback: false                      # a failed re-solve ends in the verified least-time motion: no certificate needed
sweep:
  combine: product
  parameters:
    ball:
      - "{position: [2.0, 0.0, 0.0], velocity: [-3.15, 0.0, 2.86]}"
      - "{random_seed: 1}"
      - "{random_seed: 2}"
      - "{random_seed: 3}"
      - "{random_seed: 4}"
      - "{random_seed: 5}"
      - "{random_seed: 6}"
      - "{random_seed: 7}"
      - "{random_seed: 8}"
      - "{random_seed: 9}"
      - "{random_seed: 10}"
    # the plant (the simulated robot) against the controller's model: nominal,
    # +0 % written out, then one factor at a time at -10 % and +10 %
    loop.plant:
      - "{}"
      - "{link_mass_scales: [1, 1, 1, 1, 1, 1], torque_limit_scales: [1, 1, 1, 1, 1, 1], viscous_friction_scale: 1, coulomb_friction_scale: 1}"
      - "{link_mass_scales: [0.9, 1, 1, 1, 1, 1]}"
      - "{link_mass_scales: [1.1, 1, 1, 1, 1, 1]}"
      - "{link_mass_scales: [1, 0.9, 1, 1, 1, 1]}"
      - "{link_mass_scales: [1, 1.1, 1, 1, 1, 1]}"
      - "{link_mass_scales: [1, 1, 0.9, 1, 1, 1]}"
      - "{link_mass_scales: [1, 1, 1.1, 1, 1, 1]}"
      - "{link_mass_scales: [1, 1, 1, 0.9, 1, 1]}"
      - "{link_mass_scales: [1, 1, 1, 1.1, 1, 1]}"
      - "{link_mass_scales: [1, 1, 1, 1, 0.9, 1]}"
      - "{link_mass_scales: [1, 1, 1, 1, 1.1, 1]}"
      - "{link_mass_scales: [1, 1, 1, 1, 1, 0.9]}"
      - "{link_mass_scales: [1, 1, 1, 1, 1, 1.1]}"
      - "{mass_scale: 0.9}"
      - "{mass_scale: 1.1}"
      - "{viscous_friction_scale: 0.9}"
      - "{viscous_friction_scale: 1.1}"
      - "{coulomb_friction_scale: 0.9}"
      - "{coulomb_friction_scale: 1.1}"
      - "{torque_limit_scales: [0.9, 1, 1, 1, 1, 1]}"
      - "{torque_limit_scales: [1.1, 1, 1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 0.9, 1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 1.1, 1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 1, 0.9, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 1, 1.1, 1, 1, 1]}"
      - "{torque_limit_scales: [1, 1, 1, 0.9, 1, 1]}"
      - "{torque_limit_scales: [1, 1, 1, 1.1, 1, 1]}"
      - "{torque_limit_scales: [1, 1, 1, 1, 0.9, 1]}"
      - "{torque_limit_scales: [1, 1, 1, 1, 1.1, 1]}"
      - "{torque_limit_scales: [1, 1, 1, 1, 1, 0.9]}"
      - "{torque_limit_scales: [1, 1, 1, 1, 1, 1.1]}"
