<!-- Joint `shoulder` names child link `forearm`, which does not exist. Must: ModelError::MissingLink (child, forearm, shoulder). -->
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
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="arm"/><child link="forearm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
