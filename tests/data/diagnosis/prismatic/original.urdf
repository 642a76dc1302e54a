<?xml version='1.0' encoding='utf-8'?>
<robot name="prismatic">
  <link name="base" />
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0" />
      <mass value="3" />
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015" />
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0" />
      <mass value="1.2" />
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016" />
    </inertial>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0.05 0 0.01" rpy="0 0 0" />
      <mass value="0.5" />
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006" />
    </inertial>
  </link>
  <link name="hand">
    <inertial>
      <origin xyz="0.03 0.01 0" rpy="0 0 0" />
      <mass value="0.2" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="0.00015" />
    </inertial>
  </link>
  <joint name="lift" type="prismatic">
    <parent link="base" />
    <child link="carriage" />
    <origin xyz="0 0 0.05" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="0.5" effort="200" velocity="0.3" />
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="carriage" />
    <child link="arm" />
    <origin xyz="0.1 0 0.2" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="30" velocity="2" />
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm" />
    <child link="slider" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="0.2" effort="50" velocity="0.2" />
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="slider" />
    <child link="hand" />
    <origin xyz="0.1 0 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="5" velocity="3" />
  </joint>
</robot>