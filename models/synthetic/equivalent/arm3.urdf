<?xml version="1.0"?>
<!--
  arm3: a spatial 3-DoF arm (revolute, revolute, prismatic) with a fixed tool link.
  The same robot as arm3.dh.toml (modified DH), arm3.kdl.toml and
  arm3.featherstone.toml, written independently; tests/format_equivalence.rs
  requires all four to read into the same canonical model to 1e-12.

  Each joint origin is the DH row's transform Rx(alpha)·Tx(a)·Rz(theta)·Tz(d):
    xyz = (a, -sin(alpha)·d, cos(alpha)·d),  R = Rx(alpha)·Rz(theta) = Rz(yaw)·Ry(pitch)·Rx(roll),
  with rpy printed to 17 significant digits; the axis is the child frame's z.
  (joint2: alpha = -pi/2, so Rx(-pi/2)·Rz(-1.3) = Ry(-1.3)·Rx(-pi/2): rpy = (-pi/2, -1.3, 0),
  and xyz = (0.05, 0.02, 0).)
  Inertials: origin at the CoM; link1, link3 and tool with rpy 0 (tensor about the CoM in
  link axes); link2 with its principal axes at rpy (0.3, -0.2, 0.1) and the principal
  moments as the tensor.
-->
<robot name="arm3">
  <link name="base"/>

  <link name="link1">
    <inertial>
      <origin xyz="0.021 0.013 -0.012" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.0121" ixy="-0.0013" ixz="0.0021" iyy="0.0104" iyz="0.0008" izz="0.0072"/>
    </inertial>
  </link>

  <link name="link2">
    <inertial>
      <origin xyz="0.19 0.012 -0.018" rpy="0.3 -0.2 0.1"/>
      <mass value="1.7"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0236" iyz="0" izz="0.0229"/>
    </inertial>
  </link>

  <link name="link3">
    <inertial>
      <origin xyz="0.006 -0.011 0.052" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0034" ixy="0.0002" ixz="-0.0004" iyy="0.0031" iyz="0.0005" izz="0.0009"/>
    </inertial>
  </link>

  <link name="tool">
    <inertial>
      <origin xyz="0.004 0.007 0.021" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00041" ixy="0.00003" ixz="-0.00002" iyy="0.00037" iyz="0.00004" izz="0.00022"/>
    </inertial>
  </link>

  <!-- DH row 1: a = 0.02, alpha = 0.15, theta = 0.25, d = 0.3 -->
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.02 -0.044831439742079766 0.29663132338081266" rpy="0.14540333738427469 -0.036980013554615297 0.24730643919976913"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="2"/>
  </joint>

  <!-- DH row 2: a = 0.05, alpha = -pi/2, theta = -1.3, d = 0.02 -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.05 0.02 0" rpy="-1.5707963267948966 -1.3 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8" upper="1.6" effort="30" velocity="2.5"/>
  </joint>

  <!-- DH row 3: a = 0.4, alpha = 0.7, theta = 0.2, d = 0.1 (the q = 0 slide position) -->
  <joint name="joint3" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 -0.064421768723769104 0.07648421872844885" rpy="0.69009670135294487 -0.128338310896177 0.1538165205107887"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.15" effort="200" velocity="0.5"/>
  </joint>

  <!-- DH row 4 (fixed): a = 0.03, alpha = -0.4, theta = 0.5, d = 0.08 -->
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/>
    <child link="tool"/>
    <origin xyz="0.03 0.031153467384692043 0.073684879520230812" rpy="-0.35529082299425041 0.18779905146232587 0.46618670737989293"/>
  </joint>
</robot>
