<!-- Joint `shoulder` of type "ball" (an unknown type). Must: ModelError::UnsupportedJoint naming `shoulder` and `ball`; never turned into fixed. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="ball">
    <parent link="base"/><child link="arm"/>
    
  </joint>
</robot>
