<!-- Joint origin xyz="1 2" (two values). Must: FormatError::Attribute naming joint `shoulder` <origin>, `xyz`, "has 2 values". -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 2"/><axis xyz="0 0 1"/>
  </joint>
</robot>
