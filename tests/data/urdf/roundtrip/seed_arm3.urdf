<?xml version="1.0"?>
<!-- Written by `robodyn convert` from robots/seed_arm3.yaml (robot seed_arm3, 3 joints). -->
<!-- gravity: 0 0 -9.81 m/s^2 in the world frame (link world). URDF has no gravity: robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->
<robot name="seed_arm3">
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
      <origin xyz="0.10664122589104001 -0.147423869165 0" rpy="0 0 0"/>
      <mass value="5.7966"/>
      <inertia ixx="0.12181668162300002" iyy="0.0114697533712" izz="0.122855834995" ixy="0.007143050597989989" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.385 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_3"/>
    <child link="tool"/>
    <origin xyz="0.115 -0.368 0" rpy="1.5707963267948966 0 0"/>
  </joint>
</robot>
