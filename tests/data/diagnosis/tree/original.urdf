<?xml version='1.0' encoding='utf-8'?>
<robot name="tree">
  <link name="base" />
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0" />
      <mass value="5" />
      <inertia ixx="0.12" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05" />
    </inertial>
  </link>
  <link name="left_upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0" />
      <mass value="1.5" />
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0117" iyz="0" izz="0.0117" />
    </inertial>
  </link>
  <link name="left_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0" />
      <mass value="1" />
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058" />
    </inertial>
  </link>
  <link name="right_upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0" />
      <mass value="1.5" />
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0117" iyz="0" izz="0.0117" />
    </inertial>
  </link>
  <link name="right_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0" />
      <mass value="1" />
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058" />
    </inertial>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="base" />
    <child link="torso" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="50" velocity="1" />
  </joint>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso" />
    <child link="left_upper" />
    <origin xyz="0 0.2 0.4" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2" />
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper" />
    <child link="left_fore" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="15" velocity="2" />
  </joint>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso" />
    <child link="right_upper" />
    <origin xyz="0 -0.2 0.4" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2" />
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper" />
    <child link="right_fore" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2.5" upper="2.5" effort="15" velocity="2" />
  </joint>
</robot>