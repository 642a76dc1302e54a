<?xml version='1.0' encoding='utf-8'?>
<robot name="fixed_rotated">
  <link name="base" />
  <link name="link1">
    <inertial>
      <origin xyz="0.002307692307692308 0.007230769230769231 0.15576923076923077" rpy="0 0 0" />
      <mass value="2.6" />
      <inertia ixx="0.0211351883254238" ixy="0.0003483910033701803" ixz="-0.0006866143681354235" iyy="0.02060896056072432" iyz="0.001005193696259492" izz="0.004158004960005731" />
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.18259045463522786 -0.002160602048786242 0.008555272044850473" rpy="0 0 0" />
      <mass value="1.4000000000000001" />
      <inertia ixx="0.0011709994216066453" ixy="0.00040423618332720854" ixz="-0.0013966730347662088" iyy="0.012037442628005872" iyz="0.00012750466038477734" izz="0.01164554372392361" />
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base" />
    <child link="link1" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3" upper="3" effort="20" velocity="2" />
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.020000000000000004 -2.4492935982947064e-18 0.3" rpy="-1.5707963267948968 -1.0707963267948968 -1.5707963267948966" />
    <axis xyz="0 1 0" />
    <limit lower="-2" upper="2" effort="10" velocity="2" />
  </joint>
</robot>