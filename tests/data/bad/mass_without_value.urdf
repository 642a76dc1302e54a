<!-- <mass/> of link `arm` has no value attribute. Must: FormatError::Structure naming `arm` <mass> and `value`. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
