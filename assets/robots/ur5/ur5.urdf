<?xml version="1.0"?>
<!-- written by mbm robot fit-primitives from ur5.yaml -->
<robot name="ur5_robotiq85">
  <link name="offset_link">
  </link>
  <link name="base_link">
    <visual>
      <origin xyz="4.3e-05 -0.091817 0.005468" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.038367" radius="0.006331"/></geometry>
      <material name="base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-3e-06 -7.6e-05 0.009" rpy="4e-06 -1.5e-05 0"/>
      <geometry><cylinder length="0.026003" radius="0.074742"/></geometry>
      <material name="base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="4.3e-05 -0.091817 0.005468" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.038367" radius="0.006331"/></geometry>
    </collision>
    <collision>
      <origin xyz="-3e-06 -7.6e-05 0.009" rpy="4e-06 -1.5e-05 0"/>
      <geometry><cylinder length="0.026003" radius="0.074742"/></geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <visual>
      <origin xyz="4.8e-05 0.005377 -0.005053" rpy="0 0 2.4e-05"/>
      <geometry><box size="0.120905 0.132248 0.122294"/></geometry>
      <material name="shoulder_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-7.9e-05 0.01311 0.059103" rpy="0 0 0"/>
      <geometry><cylinder length="0.01002" radius="0.060834"/></geometry>
      <material name="shoulder_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.000105 0.035715 0.065786" rpy="0 0 0.010585"/>
      <geometry><box size="0.098037 0.049495 0.007347"/></geometry>
      <material name="shoulder_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="4.8e-05 0.005377 -0.005053" rpy="0 0 2.4e-05"/>
      <geometry><box size="0.120905 0.132248 0.122294"/></geometry>
    </collision>
    <collision>
      <origin xyz="-7.9e-05 0.01311 0.059103" rpy="0 0 0"/>
      <geometry><cylinder length="0.01002" radius="0.060834"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.000105 0.035715 0.065786" rpy="0 0 0.010585"/>
      <geometry><box size="0.098037 0.049495 0.007347"/></geometry>
    </collision>
  </link>
  <link name="upper_arm_link">
    <visual>
      <origin xyz="0 0.001668 0.425" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.135737" radius="0.063002"/></geometry>
      <material name="upper_arm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.001699 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.135798" radius="0.063002"/></geometry>
      <material name="upper_arm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.000232 3.2e-05 0.212426" rpy="-0.000162 -0.000129 0"/>
      <geometry><cylinder length="0.38323" radius="0.059694"/></geometry>
      <material name="upper_arm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.001668 0.425" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.135737" radius="0.063002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.001699 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.135798" radius="0.063002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.000232 3.2e-05 0.212426" rpy="-0.000162 -0.000129 0"/>
      <geometry><cylinder length="0.38323" radius="0.059694"/></geometry>
    </collision>
  </link>
  <link name="forearm_link">
    <visual>
      <origin xyz="0 -0.004838 0.39225" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.106676" radius="0.047002"/></geometry>
      <material name="forearm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.007428 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.096166" radius="0.060002"/></geometry>
      <material name="forearm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="6.5e-05 0.00539 0.064599" rpy="-1e-06 2.1e-05 0"/>
      <geometry><cylinder length="0.050833" radius="0.046122"/></geometry>
      <material name="forearm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-1.6e-05 1.4e-05 0.227374" rpy="1.9e-05 -7.2e-05 0"/>
      <geometry><cylinder length="0.278724" radius="0.038936"/></geometry>
      <material name="forearm_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.004838 0.39225" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.106676" radius="0.047002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.007428 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.096166" radius="0.060002"/></geometry>
    </collision>
    <collision>
      <origin xyz="6.5e-05 0.00539 0.064599" rpy="-1e-06 2.1e-05 0"/>
      <geometry><cylinder length="0.050833" radius="0.046122"/></geometry>
    </collision>
    <collision>
      <origin xyz="-1.6e-05 1.4e-05 0.227374" rpy="1.9e-05 -7.2e-05 0"/>
      <geometry><cylinder length="0.278724" radius="0.038936"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <visual>
      <origin xyz="0.000145 0.09 -0.004838" rpy="0 0 -1e-06"/>
      <geometry><box size="0.07949 0.087001 0.106677"/></geometry>
      <material name="wrist_1_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.000145 0.09 -0.004838" rpy="0 0 -1e-06"/>
      <geometry><box size="0.07949 0.087001 0.106677"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <visual>
      <origin xyz="-9.8e-05 -0.004844 0.091266" rpy="0 0 2e-06"/>
      <geometry><box size="0.079585 0.106689 0.086233"/></geometry>
      <material name="wrist_2_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-9.8e-05 -0.004844 0.091266" rpy="0 0 2e-06"/>
      <geometry><box size="0.079585 0.106689 0.086233"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <visual>
      <origin xyz="0.000443 0.064575 0.002804" rpy="-1.570792 0 0"/>
      <geometry><cylinder length="0.036501" radius="0.041401"/></geometry>
      <material name="wrist_3_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.000443 0.064575 0.002804" rpy="-1.570792 0 0"/>
      <geometry><cylinder length="0.036501" radius="0.041401"/></geometry>
    </collision>
  </link>
  <link name="ee_link">
    <visual>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
      <material name="ee_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
  <link name="fts_robotside">
    <visual>
      <origin xyz="0 -0.02075 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.0435" radius="0.038826"/></geometry>
      <material name="fts_robotside_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.02075 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.0435" radius="0.038826"/></geometry>
    </collision>
  </link>
  <link name="robotiq_force_torque_frame_id">
  </link>
  <link name="fts_toolside">
  </link>
  <link name="robotiq_85_base_link">
    <visual>
      <origin xyz="0 0 0.021213" rpy="0 0 0"/>
      <geometry><cylinder length="0.050427" radius="0.038501"/></geometry>
      <material name="robotiq_85_base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.051479" rpy="0 0 0.00133"/>
      <geometry><box size="0.084282 0.029252 0.014107"/></geometry>
      <material name="robotiq_85_base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.069639" rpy="0 0 0"/>
      <geometry><box size="0.086887 0.026001 0.026214"/></geometry>
      <material name="robotiq_85_base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.089817" rpy="0 0 0"/>
      <geometry><box size="0.065382 0.024 0.018143"/></geometry>
      <material name="robotiq_85_base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.021213" rpy="0 0 0"/>
      <geometry><cylinder length="0.050427" radius="0.038501"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.051479" rpy="0 0 0.00133"/>
      <geometry><box size="0.084282 0.029252 0.014107"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.069639" rpy="0 0 0"/>
      <geometry><box size="0.086887 0.026001 0.026214"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.089817" rpy="0 0 0"/>
      <geometry><box size="0.065382 0.024 0.018143"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_left_inner_knuckle_link">
    <visual>
      <origin xyz="0.017293 0 0.022749" rpy="0 0.649976 0"/>
      <geometry><box size="0.014001 0.041001 0.071151"/></geometry>
      <material name="robotiq_85_left_inner_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.017293 0 0.022749" rpy="0 0.649976 0"/>
      <geometry><box size="0.014001 0.041001 0.071151"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_left_finger_tip_link">
    <visual>
      <origin xyz="0.008567 0 -0.00262" rpy="0 0.349022 0"/>
      <geometry><box size="0.034207 0.017 0.014937"/></geometry>
      <material name="robotiq_85_left_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.00383 0 0.02422" rpy="0 -4.3e-05 0"/>
      <geometry><box size="0.009942 0.024 0.041561"/></geometry>
      <material name="robotiq_85_left_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.004111 0 0.02122" rpy="0 0 0"/>
      <geometry><box size="0.009943 0.017 0.035561"/></geometry>
      <material name="robotiq_85_left_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.008567 0 -0.00262" rpy="0 0.349022 0"/>
      <geometry><box size="0.034207 0.017 0.014937"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00383 0 0.02422" rpy="0 -4.3e-05 0"/>
      <geometry><box size="0.009942 0.024 0.041561"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.004111 0 0.02122" rpy="0 0 0"/>
      <geometry><box size="0.009943 0.017 0.035561"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_left_knuckle_link">
    <visual>
      <origin xyz="0.003948 0 0" rpy="0 0 0"/>
      <geometry><box size="0.024895 0.013 0.016966"/></geometry>
      <material name="robotiq_85_left_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.026777 0 -0.001196" rpy="0 0 0"/>
      <geometry><box size="0.024764 0.012 0.015474"/></geometry>
      <material name="robotiq_85_left_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.02643 0 0.010032" rpy="0 0 0"/>
      <geometry><cylinder length="0.010983" radius="0.013685"/></geometry>
      <material name="robotiq_85_left_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.003948 0 0" rpy="0 0 0"/>
      <geometry><box size="0.024895 0.013 0.016966"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.026777 0 -0.001196" rpy="0 0 0"/>
      <geometry><box size="0.024764 0.012 0.015474"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.02643 0 0.010032" rpy="0 0 0"/>
      <geometry><cylinder length="0.010983" radius="0.013685"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_left_finger_link">
    <visual>
      <origin xyz="0.001448 0 0.023726" rpy="0 0.06095 0"/>
      <geometry><box size="0.014001 0.029001 0.0615"/></geometry>
      <material name="robotiq_85_left_finger_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.001448 0 0.023726" rpy="0 0.06095 0"/>
      <geometry><box size="0.014001 0.029001 0.0615"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_right_inner_knuckle_link">
    <visual>
      <origin xyz="0.017293 0 0.022749" rpy="0 0.649976 0"/>
      <geometry><box size="0.014001 0.041001 0.071151"/></geometry>
      <material name="robotiq_85_right_inner_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.017293 0 0.022749" rpy="0 0.649976 0"/>
      <geometry><box size="0.014001 0.041001 0.071151"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_right_finger_tip_link">
    <visual>
      <origin xyz="0.008567 0 -0.00262" rpy="0 0.349022 0"/>
      <geometry><box size="0.034207 0.017 0.014937"/></geometry>
      <material name="robotiq_85_right_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.00383 0 0.02422" rpy="0 -4.3e-05 0"/>
      <geometry><box size="0.009942 0.024 0.041561"/></geometry>
      <material name="robotiq_85_right_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.004111 0 0.02122" rpy="0 0 0"/>
      <geometry><box size="0.009943 0.017 0.035561"/></geometry>
      <material name="robotiq_85_right_finger_tip_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.008567 0 -0.00262" rpy="0 0.349022 0"/>
      <geometry><box size="0.034207 0.017 0.014937"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00383 0 0.02422" rpy="0 -4.3e-05 0"/>
      <geometry><box size="0.009942 0.024 0.041561"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.004111 0 0.02122" rpy="0 0 0"/>
      <geometry><box size="0.009943 0.017 0.035561"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_right_knuckle_link">
    <visual>
      <origin xyz="0.003948 0 0" rpy="0 0 0"/>
      <geometry><box size="0.024895 0.013 0.016966"/></geometry>
      <material name="robotiq_85_right_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.026777 0 -0.001196" rpy="0 0 0"/>
      <geometry><box size="0.024764 0.012 0.015474"/></geometry>
      <material name="robotiq_85_right_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.02643 0 0.010032" rpy="0 0 0"/>
      <geometry><cylinder length="0.010983" radius="0.013685"/></geometry>
      <material name="robotiq_85_right_knuckle_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.003948 0 0" rpy="0 0 0"/>
      <geometry><box size="0.024895 0.013 0.016966"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.026777 0 -0.001196" rpy="0 0 0"/>
      <geometry><box size="0.024764 0.012 0.015474"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.02643 0 0.010032" rpy="0 0 0"/>
      <geometry><cylinder length="0.010983" radius="0.013685"/></geometry>
    </collision>
  </link>
  <link name="robotiq_85_right_finger_link">
    <visual>
      <origin xyz="0.001448 0 0.023726" rpy="0 0.06095 0"/>
      <geometry><box size="0.014001 0.029001 0.0615"/></geometry>
      <material name="robotiq_85_right_finger_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.001448 0 0.023726" rpy="0 0.06095 0"/>
      <geometry><box size="0.014001 0.029001 0.0615"/></geometry>
    </collision>
  </link>
  <link name="tool0">
  </link>
  <joint name="offset_joint" type="fixed">
    <parent link="offset_link"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.9144" rpy="0 0 1.57"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="3.2154301718240277e-25 1.570796325 3.215430167972168e-25"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="3.2154301718240277e-25 1.570796325 3.215430167972168e-25"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="28" velocity="3.2"/>
  </joint>
  <joint name="ee_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="ee_link"/>
    <origin xyz="0 0.0823 0" rpy="0 0 1.570796325"/>
  </joint>
  <joint name="fts_fix" type="fixed">
    <parent link="ee_link"/>
    <child link="fts_robotside"/>
    <origin xyz="0.035 0 0" rpy="0 0 -1.57"/>
  </joint>
  <joint name="measurment_joint" type="fixed">
    <parent link="fts_robotside"/>
    <child link="robotiq_force_torque_frame_id"/>
    <origin xyz="0 0 0.01625" rpy="0 0 0"/>
  </joint>
  <joint name="toolside_joint" type="fixed">
    <parent link="fts_robotside"/>
    <child link="fts_toolside"/>
    <origin xyz="0 0 0.0375" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_base_joint" type="fixed">
    <parent link="fts_toolside"/>
    <child link="robotiq_85_base_link"/>
    <origin xyz="0 0 -0.037" rpy="-1.57 0 0"/>
  </joint>
  <joint name="robotiq_85_left_inner_knuckle_joint" type="fixed">
    <parent link="robotiq_85_base_link"/>
    <child link="robotiq_85_left_inner_knuckle_link"/>
    <origin xyz="0.0127000000001501 0 0.0693074999999639" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_left_finger_tip_joint" type="fixed">
    <parent link="robotiq_85_left_inner_knuckle_link"/>
    <child link="robotiq_85_left_finger_tip_link"/>
    <origin xyz="0.034585310861294 0 0.0454970193817975" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_left_knuckle_joint" type="fixed">
    <parent link="robotiq_85_base_link"/>
    <child link="robotiq_85_left_knuckle_link"/>
    <origin xyz="0.0306011444260539 0 0.0627920162695395" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_left_finger_joint" type="fixed">
    <parent link="robotiq_85_left_knuckle_link"/>
    <child link="robotiq_85_left_finger_link"/>
    <origin xyz="0.0316910442266543 0 -0.00193396375724605" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_right_inner_knuckle_joint" type="fixed">
    <parent link="robotiq_85_base_link"/>
    <child link="robotiq_85_right_inner_knuckle_link"/>
    <origin xyz="-0.0126999999998499 0 0.0693075000000361" rpy="0 0 3.14159265358979"/>
  </joint>
  <joint name="robotiq_85_right_finger_tip_joint" type="fixed">
    <parent link="robotiq_85_right_inner_knuckle_link"/>
    <child link="robotiq_85_right_finger_tip_link"/>
    <origin xyz="0.0341060475457406 0 0.0458573878541688" rpy="0 0 0"/>
  </joint>
  <joint name="robotiq_85_right_knuckle_joint" type="fixed">
    <parent link="robotiq_85_base_link"/>
    <child link="robotiq_85_right_knuckle_link"/>
    <origin xyz="-0.0306011444258893 0 0.0627920162695395" rpy="0 0 3.14159265358979"/>
  </joint>
  <joint name="robotiq_85_right_finger_joint" type="fixed">
    <parent link="robotiq_85_right_knuckle_link"/>
    <child link="robotiq_85_right_finger_link"/>
    <origin xyz="0.0317095909367246 0 -0.0016013564954687" rpy="0 0 0"/>
  </joint>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.570796325 0 0"/>
  </joint>
</robot>
