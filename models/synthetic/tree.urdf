<?xml version="1.0"?>
<!--
  semdyn synthetic model: a branching tree, a torso with two 2-link arms.

  Exercises: trees, not only chains (topological order, a link with two children).
  A KDL chain cannot hold it: kdl::write must refuse it naming `torso`.
  - torso_yaw: revolute about +z from the base; torso 5 kg.
  - left arm at (0, 0.2, 0.4), right arm at (0, -0.2, 0.4) on the torso, mirror
    images: shoulder and elbow about +y, upper arm 0.3 m (1.5 kg, CoM 0.15 m),
    forearm (1.0 kg, CoM 0.12 m). With equal angles both arms hold the same torques,
    and these equal the planar two-link closed form.
  Plausible masses, valid tensors.
-->
<robot name="tree">
  <link name="base"/>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.12" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="left_upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0117" iyz="0" izz="0.0117"/>
    </inertial>
  </link>
  <link name="left_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058"/>
    </inertial>
  </link>
  <link name="right_upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0117" iyz="0" izz="0.0117"/>
    </inertial>
  </link>
  <link name="right_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058"/>
    </inertial>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="1"/>
  </joint>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="left_upper"/>
    <origin xyz="0 0.2 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper"/>
    <child link="left_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="15" velocity="2"/>
  </joint>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="right_upper"/>
    <origin xyz="0 -0.2 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper"/>
    <child link="right_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="15" velocity="2"/>
  </joint>
</robot>
