<?xml version='1.0' encoding='utf-8'?>
<robot name="youbot_arm_store_gripper">
  <link name="arm_link_0">
    <inertial>
      <origin xyz="0.015221 -4.1e-5 0.033843000000000005" rpy="0 0 0" />
      <mass value="0.961" />
      <inertia ixx="0.001875" ixy="0" ixz="0" iyy="0.001875" iyz="0" izz="0.002775" />
    </inertial>
  </link>
  <link name="arm_link_1">
    <inertial>
      <origin xyz="0.01516 0.0035899999999999994 0.03105" rpy="0 0 0" />
      <mass value="1.39" />
      <inertia ixx="0.0032951980997193214" ixy="3.3881317890172014e-19" ixz="0.000941555290668843" iyy="0.0060091" iyz="-1.6263032587282567e-19" izz="0.00553940190028068" />
    </inertial>
  </link>
  <link name="arm_link_2">
    <inertial>
      <origin xyz="0.11397000000000002 0.015 -0.019030000000000002" rpy="0 0 0" />
      <mass value="1.318" />
      <inertia ixx="0.0005842999999999999" ixy="0" ixz="-8.673617379884035e-19" iyy="0.003163099999999995" iyz="0" izz="0.0031144999999999957" />
    </inertial>
  </link>
  <link name="arm_link_3">
    <inertial>
      <origin xyz="0.00013000000000000002 0.10441 0.02022" rpy="0 0 0" />
      <mass value="0.821" />
      <inertia ixx="0.0017276700000000006" ixy="0" ixz="0" iyy="0.0018468" iyz="0" izz="0.00041967000000000046" />
    </inertial>
  </link>
  <link name="arm_link_4">
    <inertial>
      <origin xyz="0.00015 0.05353000000000001 -0.024640000000000002" rpy="0 0 0" />
      <mass value="0.769" />
      <inertia ixx="0.0006763999999999993" ixy="-8.470329472543003e-22" ixz="1.2705494208814505e-21" iyy="0.000893558386404702" iyz="0.00019513965625936867" izz="0.0008247416135952969" />
    </inertial>
  </link>
  <link name="arm_link_5">
    <inertial>
      <origin xyz="0 0.0012 -0.01648" rpy="0 0 0" />
      <mass value="0.687" />
      <inertia ixx="6.89e-5" ixy="0" ixz="-7.623426324692275e-21" iyy="0.00016019999999999996" iyz="0" izz="0.0001934" />
    </inertial>
  </link>
  <link name="gripper_palm_link">
    <inertial>
      <origin xyz="0 0 0.0289" rpy="0 0 0" />
      <mass value="0.199" />
      <inertia ixx="0.0002324" ixy="9.785932581868618e-37" ixz="1.5981640728872952e-20" iyy="0.00020669999999999998" iyz="9.564491501340825e-21" izz="0.0003629" />
    </inertial>
  </link>
  <link name="gripper_finger_link_l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="1.667e-6" ixy="0" ixz="0" iyy="1.417e-6" iyz="0" izz="4.167e-7" />
    </inertial>
  </link>
  <link name="gripper_finger_link_r">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="1.667e-6" ixy="0" ixz="0" iyy="1.417e-6" iyz="0" izz="4.167e-7" />
    </inertial>
  </link>
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_link_0" />
    <child link="arm_link_1" />
    <origin xyz="0.024 0 0.115" rpy="3.141592653589793 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.949606435870417" upper="2.949606435870417" effort="9.5" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1" />
    <child link="arm_link_2" />
    <origin xyz="0.033 0 0" rpy="1.5707963267948966 1.5707963267948966 0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.1344640137963142" upper="1.5707963267948966" effort="9.5" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2" />
    <child link="arm_link_3" />
    <origin xyz="0.155 0 0" rpy="0 0 -1.5707963267948966" />
    <axis xyz="0 0 1" />
    <limit lower="-2.6354471705114375" upper="2.548180707911721" effort="6" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3" />
    <child link="arm_link_4" />
    <origin xyz="0 0.135 0" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7889624832941877" upper="1.7889624832941877" effort="2" velocity="1.5707963267948966" />
  </joint>
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4" />
    <child link="arm_link_5" />
    <origin xyz="0 0.1136 0" rpy="-1.5707963267948966 0 0" />
    <axis xyz="0 0 -1" />
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="1" velocity="1.5707963267948966" />
  </joint>
  <joint name="gripper_palm_joint" type="fixed">
    <parent link="arm_link_5" />
    <child link="gripper_palm_link" />
    <origin xyz="0 0 0.05716" rpy="0 0 3.141592653589793" />
  </joint>
  <joint name="gripper_finger_joint_l" type="fixed">
    <parent link="gripper_palm_link" />
    <child link="gripper_finger_link_l" />
    <origin xyz="0 0.009 0" rpy="0 0 0" />
  </joint>
  <joint name="gripper_finger_joint_r" type="fixed">
    <parent link="gripper_palm_link" />
    <child link="gripper_finger_link_r" />
    <origin xyz="0 -0.009 0" rpy="0 0 0" />
  </joint>
</robot>