# Closed loop with a moving catch point: `catchopt simulate --config experiments/closed_loop_moving.yaml`.
# The report's ball (position (2, 0, 0) m, velocity (-3.15, 0, 2.86) m/s at
# t = 0) seen by a 100 Hz camera with 5 mm noise; the catch point follows the estimate.
# Every key is checked (unknown keys are errors); omitted keys take the
# defaults of docs/experiments.md's key reference.
robot: irb120                                # robots/irb120/irb120.yaml
path:
  kind: cubic
  q_init: [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]     # start configuration [rad], at rest
  tangent_factors: [1, 1]                    # the loop's cubic: the chord q_catch - q_init at both ends
problem:                                     # the problem every solve of the loop poses
  N: 15                                      # points of the shrinking grid
  objective: energy                          # time | energy | time-energy
  t_catch: ball                              # ball: T <= T_catch - t in every solve; none: no time constraint
  torque_limits: peak                        # the URDF's effort limits (the only set the loop takes)
ball:
  position: [2.0, 0.0, 0.0]                  # [m], base frame, at t = 0
  velocity: [-3.15, 0.0, 2.86]               # [m/s]
  drag: false
  workspace_radius: 0.58                     # [m] about the shoulder (default: the robot's workspace_sphere)
  tool_offset: 0.0                           # tool tip along tool0 z [m]
loop:
  sample_time: 0.004                         # Ts [s], 250 Hz
  # Terminate when dt_0 < this * Ts. The report used 1; with sub-millisecond
  # solves the loop can keep re-solving until the first interval is a quarter
  # of a sample, which shortens the blind termination phase whose error grows
  # (see results/closed_loop/README.md).
  termination_tolerance: 0.25
  averaging: count                           # termination: count (report) | duration
  resolve: every_sample                      # every_sample | per_interval (report's loop)
  warm_start: true
  estimator: continuous                      # continuous | discrete
  estimator_gamma: 0.001
  search_half_width: 0.05
  time_after_catch: 0.2                      # [s] simulated after T_catch
  catch_radius: 0.02                         # [m]
  rest_speed: 0.1                            # [m/s]
  moving_catch_point:                        # estimate the flight from noisy observations
    camera_rate: 100.0                       # [Hz]
    noise_std: 0.005                         # [m] per axis
    seed: 7
    min_observations: 3                      # before the first plan (docs/closed_loop.md: 5 lost the throws with little time to spare)
    regeneration_tolerance: 0.01             # [m] catch-point move that regenerates the path
    regeneration_min_time: 0.1               # [s] no regeneration this close to T_catch (the report's loop: 0.05)
    regeneration_reference: chord            # old_path: the report's quartic, near the old path's remainder
    retime_target: true                      # false: T_catch kept from the last regeneration (the report's loop)
  plant:                                     # the simulated robot
    mass_scale: 1.05                         # link masses +5 % against the controller's model
    inertia_scale: 1.05
    viscous_friction_scale: 1.0              # Fv as in the URDF (the optimizer has it too: friction: coulomb_viscous)
    coulomb_friction_scale: 1.0
    integration_step: 0.00025                # RK4 step [s]
    saturate: true                           # clip at the effort limits
    position_noise_std: 0.0                  # [rad]
    velocity_noise_std: 0.0                  # [rad/s]
    seed: 1
solver: reduced                              # interior point in b alone, tridiagonal Newton matrix (docs/backends.md)
reduced:
  conic_fallback: false                      # a failed re-solve ends in the verified least-time motion: no certificate needed
