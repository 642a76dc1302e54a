<!-- Joint `finger` mimics `mount`, a fixed joint. Must: load; lint L6 error naming `finger` and `mount`. -->
<robot name="bad">
  <link name="base"/>
  <link name="plate">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base"/><child link="plate"/>
    
  </joint>
  <joint name="finger" type="continuous">
    <parent link="plate"/><child link="arm"/>
    <axis xyz="0 0 1"/><mimic joint="mount"/>
  </joint>
</robot>
