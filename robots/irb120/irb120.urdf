<?xml version="1.0"?>
<!--
  ABB IRB 120 (3 kg, 0.58 m reach). Provenance of every figure: docs/model.md.
  Kinematics, position and velocity limits, link inertials: ROS-Industrial
  abb_irb120_support (irb120_3_58_macro.xacro) [PUB], except the link_6
  inertia: the published 0.001 I is a simulator placeholder, replaced by a
  disc of the same mass (ixx 2.7e-5, iyy = izz 1.5e-5) [ASM].
  <limit effort>: peak torque proposal [100, 140, 45, 15, 17, 6.3] Nm [DER+ASM].
  <dynamics friction> (Coulomb, Nm) = 0.075 effort; <dynamics damping>
  (viscous, Nm s/rad) = 0.075 effort / max speed [ASM].
  No motor inertia (armature) is public; the model's armature defaults to 0
  (an estimate, commented out in irb120.yaml: docs/model.md, Rotor inertia).
  Nothing follows joint 6, so the tool frame is link_6 (the flange).
-->
<robot name="abb_irb120">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.04204 8.01e-05 0.07964" rpy="0 0 0"/>
      <mass value="6.215"/>
      <inertia ixx="0.0247272" ixy="-8.0784e-05" ixz="0.00130902" iyy="0.0491285" iyz="-8.0419e-06" izz="0.0472376"/>
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="9.77e-05 -0.00012 0.23841" rpy="0 0 0"/>
      <mass value="3.067"/>
      <inertia ixx="0.0142175" ixy="-1.28579e-05" ixz="-2.31364e-05" iyy="0.0144041" iyz="1.93404e-05" izz="0.0104533"/>
    </inertial>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0.00078 -0.00212 0.10124" rpy="0 0 0"/>
      <mass value="3.909"/>
      <inertia ixx="0.0603111" ixy="9.83431e-06" ixz="5.72407e-05" iyy="0.041569" iyz="-0.00050497" izz="0.0259548"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0.02281 0.00106 0.05791" rpy="0 0 0"/>
      <mass value="2.944"/>
      <inertia ixx="0.00835606" ixy="-8.01545e-05" ixz="0.00142884" iyy="0.016713" iyz="-0.000182227" izz="0.0126984"/>
    </inertial>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0.2247 0.00015 0.00041" rpy="0 0 0"/>
      <mass value="1.328"/>
      <inertia ixx="0.00284661" ixy="-2.12765e-05" ixz="-1.6435e-05" iyy="0.00401346" iyz="1.31336e-05" izz="0.0052535"/>
    </inertial>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="-0.00109 3.68e-05 6.22e-05" rpy="0 0 0"/>
      <mass value="0.546"/>
      <inertia ixx="0.000404891" ixy="1.61943e-06" ixz="8.46805e-07" iyy="0.000892825" iyz="-1.51792e-08" izz="0.000815468"/>
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="-0.00706 -0.00017 -1.32e-06" rpy="0 0 0"/>
      <mass value="0.137"/>
      <!-- [ASM] disc of the link's mass about the flange axis x; the published 0.001 I is a placeholder. -->
      <inertia ixx="2.7e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>

  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87979" upper="2.87979" velocity="4.36332" effort="100"/>
    <dynamics friction="7.5" damping="1.72"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.91986" upper="1.91986" velocity="4.36332" effort="140"/>
    <dynamics friction="10.5" damping="2.41"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.91986" upper="1.22173" velocity="4.36332" effort="45"/>
    <dynamics friction="3.4" damping="0.77"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.79253" upper="2.79253" velocity="5.58505" effort="15"/>
    <dynamics friction="1.1" damping="0.20"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.302 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="5.58505" effort="17"/>
    <dynamics friction="1.3" damping="0.23"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.072 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.98132" upper="6.98132" velocity="7.33038" effort="6.3"/>
    <dynamics friction="0.47" damping="0.064"/>
  </joint>
</robot>
