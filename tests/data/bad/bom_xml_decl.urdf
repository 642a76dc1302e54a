<?xml version="1.0" encoding="UTF-8"?>
<!-- A UTF-8 BOM directly before the XML declaration (allowed by XML 1.0). Must: load. -->
<robot name="bom">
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
</robot>
