<!-- Joint `shoulder` mimics itself. Must: load; lint L6 error naming `shoulder`. -->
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
    <axis xyz="0 0 1"/><mimic joint="shoulder" multiplier="1"/>
  </joint>
</robot>
