<!-- Joint `c` mimics `b`, which mimics `a` (chained mimics). Must: load; lint L6 error naming `c` and `b`. -->
<robot name="bad">
  <link name="base"/>
  <link name="la">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="lb">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="lc">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="a" type="continuous">
    <parent link="base"/><child link="la"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="b" type="continuous">
    <parent link="base"/><child link="lb"/>
    <axis xyz="0 0 1"/><mimic joint="a"/>
  </joint>
  <joint name="c" type="continuous">
    <parent link="base"/><child link="lc"/>
    <axis xyz="0 0 1"/><mimic joint="b"/>
  </joint>
</robot>
