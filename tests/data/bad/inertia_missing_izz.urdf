<!-- <inertia> of link `arm` has no izz. Must: FormatError::Structure naming `arm` and `izz` (never a silent zero). -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
