<?xml version='1.0' encoding='utf-8'?>
<robot name="massless_tip">
  <link name="base" />
  <link name="link1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0" />
      <mass value="1" />
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0134" iyz="0" izz="0.0134" />
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0" />
      <mass value="0.5" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0038" iyz="0" izz="0.0038" />
    </inertial>
  </link>
  <link name="tool_tip" />
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="20" velocity="2" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.4 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2" />
  </joint>
  <joint name="tool_tip_joint" type="fixed">
    <parent link="link2" />
    <child link="tool_tip" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
  </joint>
</robot>