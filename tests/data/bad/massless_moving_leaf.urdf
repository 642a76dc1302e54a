<!-- Moving leaf `finger` has no <inertial>: joint `knuckle` moves no inertia. Must: load; lint L19 error naming `knuckle`. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="finger"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="knuckle" type="continuous">
    <parent link="arm"/><child link="finger"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
