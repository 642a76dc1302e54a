<?xml version='1.0' encoding='utf-8'?>
<robot name="fixed_rotated">
  <link name="base" />
  <link name="link1">
    <inertial>
      <origin xyz="0 0.01 0.12" rpy="0 0 0" />
      <mass value="2" />
      <inertia ixx="0.008" ixy="0.0002" ixz="0" iyy="0.008" iyz="0" izz="0.003" />
    </inertial>
  </link>
  <link name="flange">
    <inertial>
      <origin xyz="0.025 0.002 0.01" rpy="0.2 0 0.3" />
      <mass value="0.6" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.002" />
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0" />
      <mass value="1.1" />
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006" />
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0 0.01 0.04" rpy="0 0 0" />
      <mass value="0.3" />
      <inertia ixx="0.0002" ixy="3e-05" ixz="0" iyy="0.0003" iyz="0" izz="0.00015" />
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="20" velocity="2" />
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="link1" />
    <child link="flange" />
    <origin xyz="0 0 0.25" rpy="3.141592653589793 -1.5707963267948966 0" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="flange" />
    <child link="link2" />
    <origin xyz="0.05 0 0.02" rpy="0 0 0.5" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="10" velocity="2" />
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link2" />
    <child link="tool" />
    <origin xyz="0.3 0 0" rpy="0.4 0.2 -0.7" />
  </joint>
</robot>