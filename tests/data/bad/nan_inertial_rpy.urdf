<!-- Inertial origin rpy="nan 0 0" (the CoM is 0 0 0). Must: an error naming link `arm`, the rpy and NaN (never a silent NaN, never blamed on the CoM). -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 0" rpy="nan 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
