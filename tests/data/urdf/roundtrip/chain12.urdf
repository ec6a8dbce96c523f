<?xml version="1.0"?>
<!-- Written by `robodyn convert` from robots/chain12.yaml (robot chain12, 12 joints). -->
<!-- gravity: 0 0 -9.80665 m/s^2 in the world frame (link world). URDF has no gravity: robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->
<!-- joint joint1: motor reflected inertia 2.9999999999999996 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint2: motor reflected inertia 3.6 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint7: motor reflected inertia 3.9478417604357436 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<!-- joint joint8: motor reflected inertia 0.384 kg m^2 (gear_ratio^2 x rotor inertia) is not expressible in URDF and is left out (Pinocchio's armature). -->
<robot name="chain12">
  <link name="world"/>
  <link name="base_link"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.014920000000000001" iyy="0.014830000000000001" izz="0.005912" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="150" velocity="2"/>
    <dynamics damping="1.5" friction="2"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.105 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.004938" iyy="0.01004" izz="0.010110000000000001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="150" velocity="2"/>
    <dynamics damping="1.8" friction="2.5"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.12619999999999998 0 -0.0042" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.0039130000000000015" iyy="0.018920000000000013" izz="0.01884000000000001" ixy="0" ixz="-0.0013619999999999997" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.15 0.06 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.06999999999999999 0 0" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.002998" iyy="0.004266000000000002" izz="0.004311000000000002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="0" velocity="0"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 -0.024" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0028129999999999995" iyy="0.002778" izz="0.002365" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.1 -0.08 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="0" velocity="0"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.11200000000000002 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.00172" iyy="0.005808999999999998" izz="0.005783" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" effort="0" velocity="0"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0.023800000000000005 0 -0.0337" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.004298" iyy="0.004982" izz="0.0020620000000000005" ixy="0" ixz="-0.0012019999999999997" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint7" type="prismatic">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0.16 0 0.1" rpy="0 0 0.5235987755982987"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.12" effort="400" velocity="0.25"/>
    <dynamics damping="40" friction="10"/>
  </joint>
  <link name="link_8">
    <inertial>
      <origin xyz="0.07339999999999999 0 -0.0044" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0009527999999999997" iyy="0.0035629999999999985" izz="0.0035320000000000013" ixy="0" ixz="-0.00038870000000000007" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint8" type="revolute">
    <parent link="link_7"/>
    <child link="link_8"/>
    <origin xyz="0.05 -0.05 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
    <dynamics damping="0.3" friction="0.5"/>
  </joint>
  <link name="link_9">
    <inertial>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0006651" iyy="0.0014950000000000007" izz="0.0014850000000000002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint9" type="revolute">
    <parent link="link_8"/>
    <child link="link_9"/>
    <origin xyz="0.12 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
  </joint>
  <link name="link_10">
    <inertial>
      <origin xyz="0.048 0 -0.004" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0004452" iyy="0.0012100000000000001" izz="0.0012019999999999995" ixy="0" ixz="-0.00015359999999999997" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint10" type="revolute">
    <parent link="link_9"/>
    <child link="link_10"/>
    <origin xyz="0.1 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
  </joint>
  <link name="link_11">
    <inertial>
      <origin xyz="0.041999999999999996 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0002128" iyy="0.00032130000000000017" izz="0.00032439999999999997" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint11" type="revolute">
    <parent link="link_10"/>
    <child link="link_11"/>
    <origin xyz="0.08 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
  </joint>
  <link name="link_12">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00013519999999999998" iyy="0.00013519999999999998" izz="0.00008736" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint12" type="revolute">
    <parent link="link_11"/>
    <child link="link_12"/>
    <origin xyz="0.06 0.05 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_12"/>
    <child link="tool"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
