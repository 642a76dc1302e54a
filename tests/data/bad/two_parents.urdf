<!-- Link `hand` is the child of joints `left_mount` and `right_mount`. Must: ModelError::TwoParents naming the link and both joints. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="hand">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="left_mount" type="fixed">
    <parent link="base"/><child link="hand"/>
    
  </joint>
  <joint name="right_mount" type="fixed">
    <parent link="arm"/><child link="hand"/>
    
  </joint>
</robot>
