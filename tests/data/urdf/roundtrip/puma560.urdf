<?xml version="1.0"?>
<!-- Written by `robodyn convert` from robots/puma560.yaml (robot puma560, 6 joints). -->
<!-- gravity: 0 0 -9.81 m/s^2 in the world frame (link world). URDF has no gravity: robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->
<!-- joint joint1: motor reflected inertia 0.784029968642 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint2: motor reflected inertia 2.324814845 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint3: motor reflected inertia 0.576873331938 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint4: motor reflected inertia 0.19079062612368 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint5: motor reflected inertia 0.17070629165700002 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint6: motor reflected inertia 0.19406450566800004 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<robot name="puma560">
  <link name="world"/>
  <link name="base_link"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0.2" iyy="0.2" izz="0.35" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.6718299999999999" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="0" velocity="0"/>
    <dynamics damping="5.801821767950799" friction="25.983606500000004"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.06799999999999996 0.006 0.2275" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.12999999999999978" iyy="0.5239999999999997" izz="0.5389999999999995" ixy="2.6020852139652106e-18" ixz="-2.7755575615628914e-16" iyz="3.469446951953614e-18"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="0" velocity="0"/>
    <dynamics damping="9.496868641825" friction="10.6197775"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0.07 0.014099999999999998" rpy="0 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.06600000000000002" iyy="0.021000000000000005" izz="0.086" ixy="-8.673617379884035e-19" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.4318 0 0.15005" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="0" velocity="0"/>
    <dynamics damping="3.9804259903721997" friction="6.36419655"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018000000000000002" iyy="0.0018000000000000002" izz="0.0013" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.0203 0.4318 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.96705972839036" effort="0" velocity="0"/>
    <dynamics damping="0.411645229697152" friction="1.06831142"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" iyy="0.0003" izz="0.0004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="0" velocity="0"/>
    <dynamics damping="0.4272830209354" friction="0.85444524"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015000000000000001" iyy="0.00015000000000000001" izz="0.00004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="0" velocity="0"/>
    <dynamics damping="0.2158232532732" friction="0.55443978"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_6"/>
    <child link="tool"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
