<?xml version='1.0' encoding='utf-8'?>
<robot name="negative_tilted_axes">
  <link name="base" />
  <link name="link1">
    <inertial>
      <origin xyz="0.03 0.01 0.05" rpy="0 0 0" />
      <mass value="1.2" />
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.0022" iyz="0" izz="0.0015" />
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.12 0 0.01" rpy="0 0 0" />
      <mass value="0.9" />
      <inertia ixx="0.0006" ixy="0" ixz="0.0001" iyy="0.004" iyz="0" izz="0.0041" />
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.1 0.02 -0.01" rpy="0 0 0" />
      <mass value="0.5" />
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.0019" />
    </inertial>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.04 0 0.02" rpy="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.0003" />
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 -1" />
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.04 0 0.1" rpy="0.1 0 0" />
    <axis xyz="0 2 0" />
    <limit lower="-2" upper="2" effort="10" velocity="2" />
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="0.25 0 0" rpy="0 0 0" />
    <axis xyz="0 0.6 0.8" />
    <limit lower="-2" upper="2" effort="5" velocity="2" />
  </joint>
  <joint name="j4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="0.2 0 0" rpy="0 0 0.3" />
    <axis xyz="0 1 -1" />
    <limit lower="-2" upper="2" effort="2" velocity="2" />
  </joint>
</robot>