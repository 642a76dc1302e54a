<!-- Prismatic joint `slide` moves a leaf `carriage` without <inertial>. Must: load; lint L19 error naming `slide` (no mass). -->
<robot name="bad">
  <link name="base"/>
  <link name="carriage"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="10" velocity="1"/>
  </joint>
</robot>
