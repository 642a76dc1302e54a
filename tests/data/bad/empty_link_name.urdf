<!-- A link and a joint child named "" (empty string). Must: FormatError/ModelError naming the empty name or its line; an empty name is not a name. -->
<robot name="bad">
  <link name="base"/>
  <link name="">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link=""/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
