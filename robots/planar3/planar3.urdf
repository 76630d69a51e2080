<?xml version="1.0"?>
<!--
  planar3: a 3-joint planar arm, an example robot for catchopt (not a
  product). Three revolute joints about the common y axis of a vertical
  plane, so gravity loads every joint; at q = 0 the arm points along x.
  Links: uniform rods of 0.05 m square section, 0.40 / 0.30 / 0.20 m long,
  3 / 2 / 1 kg (inertia about the centre of mass: axial m w^2 / 6,
  transverse m (L^2 + w^2) / 12). The fixed link `tool` at the end of link_3
  is the tool frame (the URDF's last link; catchopt keeps the fixed joint as
  a tool transform). Effort limits about 2.5x the largest gravity torque of
  each joint (24.5, 6.9, 0.98 N m with the arm horizontal); modest Coulomb
  friction and damping.
-->
<robot name="planar3">
  <link name="base_link"/>
  <link name="link_1">
    <!-- uniform rod, 0.4 m along x, 3 kg -->
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00125" ixy="0" ixz="0" iyy="0.040625" iyz="0" izz="0.040625"/>
    </inertial>
  </link>
  <link name="link_2">
    <!-- uniform rod, 0.3 m along x, 2 kg -->
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.000833333" ixy="0" ixz="0" iyy="0.0154167" iyz="0" izz="0.0154167"/>
    </inertial>
  </link>
  <link name="link_3">
    <!-- uniform rod, 0.2 m along x, 1 kg -->
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.00354167" iyz="0" izz="0.00354167"/>
    </inertial>
  </link>
  <link name="tool"/>

  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="3.0" effort="60"/>
    <dynamics friction="1.0" damping="0.3"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="4.0" effort="20"/>
    <dynamics friction="0.5" damping="0.15"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="5.0" effort="5"/>
    <dynamics friction="0.2" damping="0.05"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link_3"/>
    <child link="tool"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
