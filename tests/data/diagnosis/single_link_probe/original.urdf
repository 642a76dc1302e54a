<?xml version='1.0' encoding='utf-8'?>
<robot name="single_link_probe">
  <link name="base" />
  <link name="link">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0" />
      <mass value="2" />
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002" />
    </inertial>
  </link>
  <joint name="joint" type="revolute">
    <parent link="base" />
    <child link="link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="2" />
  </joint>
</robot>