<!-- A kinematic loop a -> b -> c -> a, with the root `base` elsewhere (base -> d). Must: ModelError::Cycle naming the root and a, b, c. -->
<robot name="bad">
  <link name="base"/>
  <link name="d">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="a">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="b">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="c">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j_base_d" type="fixed">
    <parent link="base"/><child link="d"/>
    
  </joint>
  <joint name="j_ab" type="continuous">
    <parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j_bc" type="continuous">
    <parent link="b"/><child link="c"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j_ca" type="continuous">
    <parent link="c"/><child link="a"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
