<!-- Joint `shoulder` of type "spherical" (unsupported). Must: ModelError::UnsupportedJoint naming `shoulder` and `spherical`; never turned into fixed. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="spherical">
    <parent link="base"/><child link="arm"/>
    
  </joint>
</robot>
