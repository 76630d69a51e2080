# ABB IRB 120: what its URDF cannot say. Read by experiments
# (loadRobotDescription, robot_description.hpp) into catchopt::RobotDescription;
# every figure is in SI units. Provenance tags as in docs/model.md: [PUB]
# published by ABB, [DER] derived from published figures, [ASM] assumed.
name: irb120
urdf: irb120.urdf            # relative to this file

# Holding torque set [N m] (torque_limits: holding in a scenario), one per
# joint, symmetric (tau_min = -tau_max): tau_max_j = max(H_j, 0.2 tau_peak_j)
# with H_j the largest gravity torque over the joint ranges with the rated
# 3 kg payload at the flange [DER] (docs/model.md, gravity envelope table) and
# the floor 0.2 x the peak limit for the joints gravity hardly loads (J1,
# J4-J6) [ASM rule]. Each stays above the joint's Coulomb friction.
holding_torque_limits: [20.0, 42.5, 17.6, 3.0, 3.4, 1.26]

# Workspace sphere of the catch-point heuristic (base frame).
workspace_sphere:
  # The shoulder: joint 2 axis at z = 0.29 m [PUB] (docs/model.md, joint table).
  centre: [0.0, 0.0, 0.29]   # [m]
  # Reach to the wrist centre: 0.27 + sqrt(0.07^2 + 0.302^2) = 0.580 m [DER].
  radius: 0.58               # [m]

# Reflected rotor inertia [kg m^2] at the joint side, J_rotor * N^2
# (docs/model.md, "Rotor inertia": gear ratios N [DER] from the published top
# speeds and an assumed 5000 rpm motor top speed, rotor inertias [ASM]).
# A configuration's `armature: none` leaves it out (the report's model).
armature: [0.432, 0.432, 0.216, 0.0442, 0.0442, 0.0252]
