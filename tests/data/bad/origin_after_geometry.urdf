<!-- In link `arm`'s <visual>, <origin> comes after <geometry> (urdf-rs#94 ignores it). Must: load; lint L7 warning naming `arm`. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <geometry><box size="0.3 0.3 0.3"/></geometry>
      <origin xyz="0 0 0.01"/>
    </visual>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
