<!-- <mass value="1" value="2"/>: an attribute given twice. Must: FormatError::Xml (never first-wins or last-wins). -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1" value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
