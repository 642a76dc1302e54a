<?xml version='1.0' encoding='utf-8'?>
<robot name="inertial_rpy">
  <link name="base" />
  <link name="link_a">
    <inertial>
      <origin xyz="0.02 0.01 0.08" rpy="0 0 0" />
      <mass value="1" />
      <inertia ixx="0.002" ixy="-6.123233995736766e-20" ixz="0" iyy="0.001" iyz="0" izz="0.0025" />
    </inertial>
  </link>
  <link name="link_b">
    <inertial>
      <origin xyz="0.15 -0.01 0.02" rpy="0 0 0" />
      <mass value="0.8" />
      <inertia ixx="0.004002736580426796" ixy="-0.00034789526071888195" ixz="-0.0014026673327158286" iyy="0.004438280842282629" iyz="0.0007798693896687908" izz="0.0035589825772905765" />
    </inertial>
  </link>
  <link name="link_c">
    <inertial>
      <origin xyz="0.05 0.02 0" rpy="0 0 0" />
      <mass value="0.4" />
      <inertia ixx="0.0011362357754476674" ixy="-9.320390859672258e-05" ixz="3.810533015148583e-20" iyy="0.0010637642245523327" iyz="-1.8699536995971494e-20" izz="0.0005" />
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link_a" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="10" velocity="2" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link_a" />
    <child link="link_b" />
    <origin xyz="0 0 0.2" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="10" velocity="2" />
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link_b" />
    <child link="link_c" />
    <origin xyz="0.3 0 0" rpy="0 0 0" />
    <axis xyz="1 0 0" />
    <limit lower="-2" upper="2" effort="5" velocity="2" />
  </joint>
</robot>