<!-- Link `arm` has mass 0 and a non-zero tensor. Must: load; lint L15 error naming `arm`. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
