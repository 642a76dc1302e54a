<?xml version='1.0' encoding='utf-8'?>
<robot name="continuous">
  <link name="base" />
  <link name="turntable">
    <inertial>
      <origin xyz="0.01 0 0.03" rpy="0 0 0" />
      <mass value="1.0" />
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003" />
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.15 0.01 0.02" rpy="0 0 0" />
      <mass value="0.8" />
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0062" iyz="0" izz="0.0063" />
    </inertial>
  </link>
  <link name="wheel">
    <inertial>
      <origin xyz="0.02 0.03 0.01" rpy="0 0 0" />
      <mass value="0.4" />
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0003" iyz="0.00002" izz="0.0003" />
    </inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="base" />
    <child link="turntable" />
    <origin xyz="0 0 0.05" rpy="0 0 0" />
    <axis xyz="0 0 1" />
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="turntable" />
    <child link="arm" />
    <origin xyz="0.02 0 0.08" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="10" velocity="2" />
  </joint>
  <joint name="roll" type="continuous">
    <parent link="arm" />
    <child link="wheel" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit effort="5" velocity="3" />
  </joint>
</robot>