<!-- Link `hand` is nested inside link `arm` instead of being a child of <robot>. Must: it is not a link: ModelError::MissingLink (child, hand). -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <link name="hand"/>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="arm"/><child link="hand"/>
    
  </joint>
</robot>
