<?xml version='1.0' encoding='utf-8'?>
<robot name="youbot_description_arm">

  <link name="arm_link_0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.845" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.024 0 0.048" rpy="0 0 0" />
      <geometry><cylinder radius="0.07" length="0.096" /></geometry>
    </visual>
    <collision>
      <origin xyz="0.024 0 0.048" rpy="0 0 0" />
      <geometry><cylinder radius="0.07" length="0.096" /></geometry>
    </collision>
  </link>

  <link name="arm_link_1">
    <inertial>
      <origin xyz="0.01489 0.00213 0.00213" rpy="0 0 0" />
      <mass value="2.412" />
      <inertia ixx="0.003863" ixy="-0.000979" ixz="0" iyy="0.006196" iyz="0" izz="0.006369" />
    </inertial>
    <visual>
      <origin xyz="0.01 0 0" rpy="0 0 0" />
      <geometry><cylinder radius="0.06" length="0.06" /></geometry>
    </visual>
    <collision>
      <origin xyz="0.01 0 0" rpy="0 0 0" />
      <geometry><cylinder radius="0.06" length="0.06" /></geometry>
    </collision>
  </link>

  <link name="arm_link_2">
    <inertial>
      <origin xyz="0.10453 0.0017 -0.00297" rpy="0 0 0" />
      <mass value="1.155" />
      <inertia ixx="0.000823" ixy="0" ixz="0" iyy="0.004447" iyz="0" izz="0.004439" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.0775" rpy="0 0 0" />
      <geometry><cylinder radius="0.04" length="0.155" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0775" rpy="0 0 0" />
      <geometry><cylinder radius="0.04" length="0.155" /></geometry>
    </collision>
  </link>

  <link name="arm_link_3">
    <inertial>
      <origin xyz="0.0001 0.0967 0.02107" rpy="0 0 0" />
      <mass value="0.934" />
      <inertia ixx="0.002459" ixy="0" ixz="0" iyy="0.002571" iyz="0" izz="0.000535" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.0675" rpy="0 0 0" />
      <geometry><cylinder radius="0.035" length="0.135" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0675" rpy="0 0 0" />
      <geometry><cylinder radius="0.035" length="0.135" /></geometry>
    </collision>
  </link>

  <link name="arm_link_4">
    <inertial>
      <origin xyz="0.00011 0.05103 -0.02319" rpy="0 0 0" />
      <mass value="0.877" />
      <inertia ixx="0.000869" ixy="0" ixz="0" iyy="0.001173" iyz="-0.000231" izz="0.001091" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.065" rpy="0 0 0" />
      <geometry><cylinder radius="0.03" length="0.13" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0" />
      <geometry><cylinder radius="0.03" length="0.13" /></geometry>
    </collision>
  </link>

  <link name="arm_link_5">
    <inertial>
      <origin xyz="0 0.00115 -0.01683" rpy="0 0 0" />
      <mass value="0.251" />
      <inertia ixx="0.000280" ixy="0" ixz="0" iyy="0.000339" iyz="0" izz="0.000119" />
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry><cylinder radius="0.03" length="0.07" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0" />
      <geometry><cylinder radius="0.03" length="0.07" /></geometry>
    </collision>
  </link>

  <link name="gripper_palm_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.1" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.023" rpy="0 0 0" />
      <geometry><box size="0.05 0.09 0.046" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.023" rpy="0 0 0" />
      <geometry><box size="0.05 0.09 0.046" /></geometry>
    </collision>
  </link>

  <link name="gripper_finger_link_l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <geometry><box size="0.01 0.016 0.04" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <geometry><box size="0.01 0.016 0.04" /></geometry>
    </collision>
  </link>

  <link name="gripper_finger_link_r">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <geometry><box size="0.01 0.016 0.04" /></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <geometry><box size="0.01 0.016 0.04" /></geometry>
    </collision>
  </link>

  
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_link_0" />
    <child link="arm_link_1" />
    <origin xyz="0.024 0 0.096" rpy="0 0 2.9670597283903604" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="5.899213" effort="9.5" velocity="1.5707963267948966" />
    <dynamics damping="1" friction="1" />
  </joint>

  
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1" />
    <child link="arm_link_2" />
    <origin xyz="0.033 0 0.019" rpy="0 -1.1344640137963142 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.705260" effort="9.5" velocity="1.5707963267948966" />
    <dynamics damping="1" friction="1" />
  </joint>

  
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2" />
    <child link="arm_link_3" />
    <origin xyz="0 0 0.155" rpy="0 2.548180707911721 0" />
    <axis xyz="0 1 0" />
    <limit lower="-5.183628" upper="0" effort="6" velocity="1.5707963267948966" />
    <dynamics damping="1" friction="1" />
  </joint>

  
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3" />
    <child link="arm_link_4" />
    <origin xyz="0 0 0.135" rpy="0 -1.7889624832941877 0" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="3.577925" effort="2" velocity="1.5707963267948966" />
    <dynamics damping="1" friction="1" />
  </joint>

  
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4" />
    <child link="arm_link_5" />
    <origin xyz="-0.002 0 0.130" rpy="0 0 2.923426497090502" />
    <axis xyz="0 0 -1" />
    <limit lower="0" upper="5.846853" effort="1" velocity="1.5707963267948966" />
    <dynamics damping="1" friction="1" />
  </joint>

  
  <joint name="gripper_palm_joint" type="fixed">
    <parent link="arm_link_5" />
    <child link="gripper_palm_link" />
    <origin xyz="0 0 0" rpy="0 0 0" />
  </joint>

  
  <joint name="gripper_finger_joint_l" type="prismatic">
    <parent link="gripper_palm_link" />
    <child link="gripper_finger_link_l" />
    <origin xyz="0.004 0.008 0.046" rpy="0 0 3.141592653589793" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="0.0115" effort="1" velocity="0.1" />
  </joint>

  
  <joint name="gripper_finger_joint_r" type="prismatic">
    <parent link="gripper_palm_link" />
    <child link="gripper_finger_link_r" />
    <origin xyz="0.004 -0.008 0.046" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="0" upper="0.0115" effort="1" velocity="0.1" />
  </joint>

</robot>