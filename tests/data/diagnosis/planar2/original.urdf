<?xml version='1.0' encoding='utf-8'?>
<robot name="planar2">
  <link name="base" />
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0" />
      <mass value="2" />
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.04186666666666666" iyz="0" izz="0.04186666666666666" />
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0" />
      <geometry><cylinder radius="0.02" length="0.5" /></geometry>
    </visual>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0" />
      <mass value="1.5" />
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.020150000000000005" iyz="0" izz="0.020150000000000005" />
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0" />
      <geometry><cylinder radius="0.02" length="0.4" /></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="3" />
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.5 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="3" />
  </joint>
</robot>