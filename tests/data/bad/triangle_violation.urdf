<!-- mia_hand-like tensor (mujoco#375): ixx 1.486e-6 > iyy + izz = 5e-7 + 8e-7. Must: load; lint L18 error naming `arm` with the numbers. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1.486e-6" ixy="0" ixz="0" iyy="5e-7" iyz="0" izz="8e-7"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
