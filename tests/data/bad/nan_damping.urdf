<!-- Joint `shoulder` with <dynamics damping="nan"/>. Must: an Attribute error naming `shoulder` <dynamics> `damping` (never a silent NaN). -->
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
    <axis xyz="0 0 1"/><dynamics damping="nan" friction="0"/>
  </joint>
</robot>
