<?xml version='1.0' encoding='utf-8'?>
<robot name="youbot5">
  <link name="arm_link_0">
    <inertial>
      <origin xyz="0.015 0 0.034" rpy="0 0 0" />
      <mass value="0.961" />
      <inertia ixx="0.001875" ixy="0" ixz="0" iyy="0.001875" iyz="0" izz="0.002775" />
    </inertial>
  </link>
  <link name="arm_link_1">
    <inertial>
      <origin xyz="0.01516 -0.00359 -0.01205" rpy="0 -0.3 0" />
      <mass value="1.39" />
      <inertia ixx="0.0029525" ixy="0" ixz="0" iyy="0.0060091" iyz="0" izz="0.0058821" />
    </inertial>
  </link>
  <link name="arm_link_2">
    <inertial>
      <origin xyz="0.015 -0.01903 0.11397" rpy="0 0 0" />
      <mass value="1.318" />
      <inertia ixx="0.0031631" ixy="0.00001" ixz="0.00002" iyy="0.0031145" iyz="-0.00003" izz="0.0005843" />
    </inertial>
  </link>
  <link name="arm_link_3">
    <inertial>
      <origin xyz="-0.00013 0.02022 0.10441" rpy="0.1 -0.2 0.05" />
      <mass value="0.821" />
      <inertia ixx="0.0017277" ixy="0" ixz="0" iyy="0.0004197" iyz="0" izz="0.0018468" />
    </inertial>
  </link>
  <link name="arm_link_4">
    <inertial>
      <origin xyz="-0.00015 -0.02464 0.05353" rpy="0.6981317007977318 0 0" />
      <mass value="0.769" />
      <inertia ixx="0.0006764" ixy="0" ixz="0" iyy="0.000661" iyz="0" izz="0.0010573" />
    </inertial>
  </link>
  <link name="arm_link_5">
    <inertial>
      <origin xyz="0.002 -0.0012 -0.03288" rpy="0 0 0.3" />
      <mass value="0.687" />
      <inertia ixx="0.0000689" ixy="0.000005" ixz="0" iyy="0.0001602" iyz="0" izz="0.0001934" />
    </inertial>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0289" rpy="0 0 0" />
      <mass value="0.199" />
      <inertia ixx="0.0002324" ixy="0" ixz="0" iyy="0.0003629" iyz="0" izz="0.0002067" />
    </inertial>
  </link>
  <link name="arm_tip" />
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_link_0" />
    <child link="arm_link_1" />
    <origin xyz="0.024 0 0.096" rpy="0 0 2.9670597283903604" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="5.899213" effort="9.5" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1" />
    <child link="arm_link_2" />
    <origin xyz="0.033 0 0.019" rpy="0 -1.1344640137963142 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.705260" effort="9.5" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2" />
    <child link="arm_link_3" />
    <origin xyz="0 0 0.155" rpy="0 2.548180707911721 0" />
    <axis xyz="0 1 0" />
    <limit lower="-5.183628" upper="0" effort="6" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3" />
    <child link="arm_link_4" />
    <origin xyz="0 0 0.135" rpy="0 -1.7889624832941877 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="3.577925" effort="2" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4" />
    <child link="arm_link_5" />
    <origin xyz="-0.002 0 0.130" rpy="0 0 2.923426497090502" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="5.846853" effort="1" velocity="1.5707963267948966" />
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="arm_link_5" />
    <child link="palm" />
    <origin xyz="0 0 0.05716" rpy="0 0 0.4" />
  </joint>
  <joint name="arm_tip_joint" type="fixed">
    <parent link="palm" />
    <child link="arm_tip" />
    <origin xyz="0 0 0.1" rpy="0 0 0" />
  </joint>
</robot>