# planar3: the 3-joint planar example arm (planar3.urdf). What its URDF
# cannot say; the keys are described in robots/README.md.
name: planar3
urdf: planar3.urdf      # relative to this file
# No holding_torque_limits and no workspace_sphere: `torque_limits: holding`
# and the catch point are refused for this robot, with its name.
# Reflected rotor inertia [kg m^2] at the joint side, J_rotor * ratio^2
# (e.g. 5e-6 kg m^2 rotors behind 100:1, 80:1 and 50:1 gears).
armature: [0.05, 0.032, 0.0125]
# tool_link: tool       # the default: the URDF's last link
