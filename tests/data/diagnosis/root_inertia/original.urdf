<?xml version='1.0' encoding='utf-8'?>
<robot name="root_inertia">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0" />
      <mass value="4" />
      <inertia ixx="0.03333333333333333" ixy="0" ixz="0" iyy="0.03333333333333333" iyz="0" izz="0.06" />
    </inertial>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.02 0 0.05" rpy="0 0 0" />
      <mass value="1.5" />
      <inertia ixx="0.003" ixy="0" ixz="0.0002" iyy="0.003" iyz="0" izz="0.002" />
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0" />
      <mass value="1" />
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0135" iyz="0" izz="0.0135" />
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="20" velocity="2" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.05 0 0.1" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="20" velocity="2" />
  </joint>
</robot>