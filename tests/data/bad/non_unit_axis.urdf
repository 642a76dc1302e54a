<!-- Joint `shoulder` with axis xyz="0 2 0" (norm 2). Must: load; lint L8 warning naming `shoulder` and the norm. -->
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
    <axis xyz="0 2 0"/>
  </joint>
</robot>
