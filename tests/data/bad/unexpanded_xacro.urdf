<!-- A xacro file that was never expanded: mass value="${arm_mass}". Must: FormatError::Attribute naming link `arm`, `value` and "${arm_mass}". -->
<robot name="bad" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="arm_mass" value="1"/>
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="${arm_mass}"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
