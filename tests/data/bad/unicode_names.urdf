<!-- Unicode link and joint names; link `épaule_肩` has mass -1. Must: load; lint L15 error naming `épaule_肩` exactly. -->
<robot name="ロボット">
  <link name="基座"/>
  <link name="épaule_肩">
    <inertial>
      <mass value="-1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="関節_1" type="continuous">
    <parent link="基座"/><child link="épaule_肩"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
