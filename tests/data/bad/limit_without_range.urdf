<!-- Revolute `shoulder` <limit> without lower/upper: URDF defaults both to 0. Must: load; lint L11 warning (cannot move) naming `shoulder`. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit effort="10" velocity="1"/>
  </joint>
</robot>
