<!-- Every link is the child of a joint (a <-> b): no root. Must: ModelError::NoRoot, naming the joints j_ab and j_ba that close the loop. -->
<robot name="bad">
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
  <joint name="j_ab" type="continuous">
    <parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j_ba" type="continuous">
    <parent link="b"/><child link="a"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
