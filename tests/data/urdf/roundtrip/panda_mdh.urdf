<?xml version="1.0"?>
<!-- Written by `robodyn convert` from robots/panda_mdh.yaml (robot panda_mdh, 7 joints). -->
<!-- gravity: 0 0 -9.81 m/s^2 in the world frame (link world). URDF has no gravity: robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->
<robot name="panda_mdh">
  <link name="world"/>
  <link name="base_link"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.003875 0.002081 0" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" iyy="0.70661" izz="0.009117" ixy="-0.00013900000000000002" ixz="0.006772" iyz="0.019169"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="0" velocity="0"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.003141 -0.028719999999999996 0.0034949999999999994" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" iyy="0.02811" izz="0.025995" ixy="-0.003925" ixz="0.010254" iyz="0.000704"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="0" velocity="0"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.027518 0.03925200000000001 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" iyy="0.03615499999999999" izz="0.010829999999999998" ixy="-0.004761" ixz="-0.011396" iyz="-0.012805000000000002"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" iyy="0.019552" izz="0.028323000000000008" ixy="0.007796000000000001" ixz="-0.0013319999999999999" iyz="0.008641"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="0" velocity="0"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" iyy="0.029474" izz="0.008627" ixy="-0.002117" ixz="-0.004037" iyz="0.00022900000000000004"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="0" velocity="0"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517000000000002" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.0019640000000000005" iyy="0.004354000000000002" izz="0.005433000000000003" ixy="0.00010899999999999994" ixz="-0.0011580000000000002" iyz="0.000341"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="0" velocity="0"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0.010517 -0.004252 -0.04540299999999999" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" iyy="0.010027" izz="0.004815" ixy="-0.000428" ixz="-0.001196" iyz="-0.0007410000000000001"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0.088 -0.107 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_7"/>
    <child link="tool"/>
    <origin xyz="0 0 0.10300000000000001" rpy="0 0 -0.7853981633974483"/>
  </joint>
</robot>
