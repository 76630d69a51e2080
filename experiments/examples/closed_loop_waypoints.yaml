# The closed loop on a user's own path: the spline through the 5 IRB 120
# configurations of irb120_waypoints.csv, with a ball thrown so that it
# passes the tool point at the last waypoint 0.7 s after the throw.
#   catchopt simulate --config experiments/examples/closed_loop_waypoints.yaml --json
# A waypoint path fixes its own end: the catch configuration is the last
# waypoint, the catch point the tool there, and T_catch the time the ball's
# flight comes nearest that point (docs/closed_loop.md). A ball that never
# passes within loop.catch_radius of it is run all the same and reported
# "caught": false with a message.
robot: irb120
path:
  kind: waypoints
  file: irb120_waypoints.csv               # home pose to a grasp pose, 5 rows of q1..q6 [rad]
problem:
  N: 15                                    # points of the shrinking grid
  objective: energy                        # the arm arrives at T_catch, no sooner
  t_catch: ball                            # T <= T_catch - t in every solve
  velocity_limits: true                    # the URDF's joint speed limits
ball:
  # x(0.7 s) = (0.3289, 0.4790, 0.3489) m, the tool point of the last waypoint:
  # v0 = (x(T) - x0 - g T^2 / 2) / T with T = 0.7 s, no drag.
  position: [2.0, 0.5, 0.0]                # [m], base frame, at t = 0
  velocity: [-2.3873528076383193, -0.029970594493496136, 3.93198266866028]   # [m/s]
loop:
  termination_tolerance: 0.25              # as experiments/closed_loop.yaml
  catch_radius: 0.02                       # [m]
  # The plant is the controller's model, the URDF's viscous friction included
  # (the optimizer models it: problem.friction defaults to coulomb_viscous).
solver: ipm
