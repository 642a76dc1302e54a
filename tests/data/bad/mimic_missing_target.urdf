<!-- Joint `finger_b_joint` mimics `finger_c`, which does not exist. Must: ModelError::MissingMimicTarget naming both. -->
<robot name="bad">
  <link name="base"/>
  <link name="finger_a">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="finger_b">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="finger_a_joint" type="continuous">
    <parent link="base"/><child link="finger_a"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="finger_b_joint" type="continuous">
    <parent link="base"/><child link="finger_b"/>
    <axis xyz="0 0 1"/><mimic joint="finger_c"/>
  </joint>
</robot>
