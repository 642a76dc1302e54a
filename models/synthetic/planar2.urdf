<?xml version="1.0"?>
<!--
  semdyn synthetic model: planar2, a two-link planar arm with a closed-form g(q).

  Exercises: the statics against an analytic answer on a model simple enough to
  check by hand.
  - Both joints turn about +y; the links lie along +x of their frames; gravity is
    (0, 0, -9.81) in the base frame, so positive q lowers the arm.
  - l1 = 0.5 m, l2 = 0.4 m, m1 = 2 kg, m2 = 1.5 kg, each CoM at its link's midpoint
    (lc1 = 0.25 m, lc2 = 0.2 m).
  - Inertias: slender rods along x, written as thin solid cylinders of radius
    r = 0.02 m so that the tensors stay positive definite:
    ixx = m r²/2, iyy = izz = m (3 r² + l²)/12.
  Holding torques (what the joints must supply), g = 9.81:
    τ1 = -g [ (m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1 + q2) ]
    τ2 = -g m2 lc2 cos(q1 + q2)
-->
<robot name="planar2">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.04186666666666666" iyz="0" izz="0.04186666666666666"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
    </visual>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.020150000000000005" iyz="0" izz="0.020150000000000005"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="3"/>
  </joint>
</robot>
