description: >
  Sensitivity of the energy-optimal catch to the ball estimator's noise
  (beyond the report): experiments/sensitivity.yaml's loop on the report's
  ball with the catch point moving with the estimate from the 100 Hz
  camera (loop.moving_catch_point, as experiments/closed_loop_moving.yaml),
  the observation noise per axis from 1 mm to 4 cm, 10 noise seeds each.
  Run by `catchopt reproduce --only sensitivity`.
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
  plant: {}                                  # the controller's own model
  moving_catch_point:                        # as experiments/closed_loop_moving.yaml
    camera_rate: 100.0
    noise_std: 0.005                         # [m] per axis (each cell sets it)
    seed: 1
    min_observations: 3
    regeneration_tolerance: 0.01
    regeneration_min_time: 0.1
solver: reduced                              # interior point in b alone, tridiagonal Newton matrix (docs/backends.md)
reduced:
  conic_fallback: false                      # a failed re-solve ends in the verified least-time motion: no certificate needed
sweep:
  combine: product
  parameters:
    loop.moving_catch_point.noise_std: [0.001, 0.0025, 0.005, 0.01, 0.02, 0.04]
    loop.moving_catch_point.seed: {range: [1, 10, 1]}
