<?xml version="1.0"?>
<!-- Written by `robodyn convert` from robots/seed_arm.yaml (robot seed_arm, 6 joints). -->
<!-- gravity: 0 0 -9.81 m/s^2 in the world frame (link world). URDF has no gravity: robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->
<robot name="seed_arm">
  <link name="world"/>
  <link name="base_link"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.11780000000000002 0 0" rpy="0 0 0"/>
      <mass value="4.8428"/>
      <inertia ixx="0.01029" iyy="0.01092" izz="0.016259999999999997" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="waist" type="continuous">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.307 0 0" rpy="0 0 0"/>
      <mass value="4.9606"/>
      <inertia ixx="0.01027" iyy="0.0896900000000001" izz="0.08392000000000005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.13 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.09409999999999999 0 0" rpy="0 0 0"/>
      <mass value="2.3183"/>
      <inertia ixx="0.003936" iyy="0.0073110000000000085" izz="0.006266000000000008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.385 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 -0.0645" rpy="0 0 0"/>
      <mass value="2.2531"/>
      <inertia ixx="0.022730000000000004" iyy="0.020960000000000003" izz="0.002942" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="forearm_roll" type="continuous">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.115 -0.271 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 -0.0411 0" rpy="0 0 0"/>
      <mass value="1.0895"/>
      <inertia ixx="0.0009947999999999997" iyy="0.0005005" izz="0.0008662999999999995" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wrist_pitch" type="continuous">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <mass value="0.1357"/>
      <inertia ixx="0.00005542" iyy="0.00005542" izz="0.0001086" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="flange_roll" type="continuous">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 -0.097 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_6"/>
    <child link="tool"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
