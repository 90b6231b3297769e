<?xml version="1.0"?>
<!-- written by mbm robot fit-primitives from baxter.yaml -->
<robot name="baxter">
  <link name="base">
  </link>
  <link name="torso">
    <visual>
      <origin xyz="-0.062123 0.000162 0.253084" rpy="-1e-06 -0.086618 0"/>
      <geometry><cylinder length="0.670603" radius="0.215305"/></geometry>
      <material name="torso_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.062123 0.000162 0.253084" rpy="-1e-06 -0.086618 0"/>
      <geometry><cylinder length="0.670603" radius="0.215305"/></geometry>
    </collision>
  </link>
  <link name="head">
    <visual>
      <origin xyz="-0.02 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
      <material name="head_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <link name="screen">
  </link>
  <link name="display">
  </link>
  <link name="left_arm_mount">
  </link>
  <link name="left_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
      <material name="left_upper_shoulder_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
      <material name="left_lower_shoulder_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_elbow">
    <visual>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
      <material name="left_upper_elbow_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
      <material name="left_lower_elbow_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_forearm">
    <visual>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
      <material name="left_upper_forearm_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
      <material name="left_lower_forearm_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_wrist">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
      <material name="left_wrist_colour"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_hand">
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
      <material name="left_hand_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="left_gripper_base">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.141592653589793"/>
      <geometry><cylinder length="0.1" radius="0.029"/></geometry>
      <material name="left_gripper_base_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.141592653589793"/>
      <geometry><cylinder length="0.1" radius="0.029"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_l_finger">
    <visual>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="l_gripper_l_finger_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_l_finger_2">
    <visual>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="l_gripper_l_finger_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_l_finger_tip">
    <visual>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
      <material name="l_gripper_l_finger_tip_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_r_finger">
    <visual>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="l_gripper_r_finger_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_r_finger_2">
    <visual>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="l_gripper_r_finger_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_r_finger_tip">
    <visual>
      <origin xyz="0 0.0045 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
      <material name="l_gripper_r_finger_tip_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.0045 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
    </collision>
  </link>
  <link name="left_gripper">
  </link>
  <link name="left_upper_forearm_visual">
    <visual>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
      <material name="left_upper_forearm_visual_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_elbow_visual">
    <visual>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
      <material name="left_upper_elbow_visual_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="pedestal">
    <visual>
      <origin xyz="0 0 -0.361833" rpy="0 0 0"/>
      <geometry><cylinder length="0.603954" radius="0.164148"/></geometry>
      <material name="pedestal_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.361833" rpy="0 0 0"/>
      <geometry><cylinder length="0.603954" radius="0.164148"/></geometry>
    </collision>
  </link>
  <link name="pedestal_2">
    <visual>
      <origin xyz="-0.042452 0 -0.78539" rpy="0 0 0"/>
      <geometry><box size="0.92104 0.833327 0.279581"/></geometry>
      <material name="pedestal_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.042452 0 -0.78539" rpy="0 0 0"/>
      <geometry><box size="0.92104 0.833327 0.279581"/></geometry>
    </collision>
  </link>
  <link name="right_arm_mount">
  </link>
  <link name="right_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
      <material name="right_upper_shoulder_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
      <material name="right_lower_shoulder_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_elbow">
    <visual>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
      <material name="right_upper_elbow_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
      <material name="right_lower_elbow_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_forearm">
    <visual>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
      <material name="right_upper_forearm_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
      <material name="right_lower_forearm_colour"><color rgba="0.5 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.1" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_wrist">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
      <material name="right_wrist_colour"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_hand">
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
      <material name="right_hand_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="right_gripper_base">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.141592653589793"/>
      <geometry><cylinder length="0.1" radius="0.029"/></geometry>
      <material name="right_gripper_base_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.141592653589793"/>
      <geometry><cylinder length="0.1" radius="0.029"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_l_finger">
    <visual>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="r_gripper_l_finger_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_l_finger_2">
    <visual>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="r_gripper_l_finger_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_l_finger_tip">
    <visual>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
      <material name="r_gripper_l_finger_tip_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_r_finger">
    <visual>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="r_gripper_r_finger_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_r_finger_2">
    <visual>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="r_gripper_r_finger_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_r_finger_tip">
    <visual>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
      <material name="r_gripper_r_finger_tip_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.0045 -0.015" rpy="0 0 3.141592653589793"/>
      <geometry><box size="0.042 0.0065 0.037"/></geometry>
    </collision>
  </link>
  <link name="right_gripper">
  </link>
  <link name="right_upper_forearm_visual">
    <visual>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
      <material name="right_upper_forearm_visual_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_elbow_visual">
    <visual>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
      <material name="right_upper_elbow_visual_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_2">
    <visual>
      <origin xyz="0.058948 -0.238182 0.123475" rpy="0 0 0.245303"/>
      <geometry><box size="0.155565 0.198758 0.142001"/></geometry>
      <material name="torso_collision_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.058948 -0.238182 0.123475" rpy="0 0 0.245303"/>
      <geometry><box size="0.155565 0.198758 0.142001"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_3">
    <visual>
      <origin xyz="0.058887 0.237899 0.123475" rpy="0 0 -0.246847"/>
      <geometry><box size="0.15442 0.198323 0.142001"/></geometry>
      <material name="torso_collision_3_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.058887 0.237899 0.123475" rpy="0 0 -0.246847"/>
      <geometry><box size="0.15442 0.198323 0.142001"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_4">
    <visual>
      <origin xyz="-0.139466 0 0.047068" rpy="0 -0.548505 0"/>
      <geometry><box size="0.060547 0.452874 0.154934"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.155041 0 0.3644" rpy="0 0.097425 0"/>
      <geometry><box size="0.069397 0.452821 0.505932"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.06595 -0.174646 0.004468" rpy="0.646402 -0.00739 0.345843"/>
      <geometry><box size="0.061967 0.040353 0.033466"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.06595 0.174646 0.004468" rpy="-0.646406 -0.007386 -0.345838"/>
      <geometry><box size="0.061967 0.040353 0.033466"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.139466 0 0.047068" rpy="0 -0.548505 0"/>
      <geometry><box size="0.060547 0.452874 0.154934"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.155041 0 0.3644" rpy="0 0.097425 0"/>
      <geometry><box size="0.069397 0.452821 0.505932"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.06595 -0.174646 0.004468" rpy="0.646402 -0.00739 0.345843"/>
      <geometry><box size="0.061967 0.040353 0.033466"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.06595 0.174646 0.004468" rpy="-0.646406 -0.007386 -0.345838"/>
      <geometry><box size="0.061967 0.040353 0.033466"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_5">
    <visual>
      <origin xyz="0.017765 8e-06 0.186047" rpy="0.001319 0.003564 0"/>
      <geometry><box size="0.359526 0.447918 0.034926"/></geometry>
      <material name="torso_collision_5_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.017765 8e-06 0.186047" rpy="0.001319 0.003564 0"/>
      <geometry><box size="0.359526 0.447918 0.034926"/></geometry>
    </collision>
  </link>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_pan" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.686" rpy="0 0 0"/>
  </joint>
  <joint name="head_nod" type="fixed">
    <parent link="head"/>
    <child link="screen"/>
    <origin xyz="0.1227 0 0" rpy="1.7505700000000002 0 1.57079632679"/>
  </joint>
  <joint name="display_joint" type="fixed">
    <parent link="screen"/>
    <child link="display"/>
    <origin xyz="0 -0.016 0" rpy="0 0 0"/>
  </joint>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" effort="50" velocity="1.5"/>
  </joint>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
  </joint>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" effort="50" velocity="1.5"/>
  </joint>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="0 -1.5707963267948966 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
  </joint>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="0 -1.5707963267948966 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" effort="15" velocity="4"/>
  </joint>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <joint name="left_gripper_base" type="fixed">
    <parent link="left_hand"/>
    <child link="left_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_l_finger_joint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="l_gripper_l_finger"/>
    <origin xyz="0 0.069333 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_l_finger_2_joint" type="fixed">
    <parent link="l_gripper_l_finger"/>
    <child link="l_gripper_l_finger_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_l_finger_tip_joint" type="fixed">
    <parent link="l_gripper_l_finger"/>
    <child link="l_gripper_l_finger_tip"/>
    <origin xyz="0 0.01725 0.1127" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_r_finger_joint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="l_gripper_r_finger"/>
    <origin xyz="0 -0.069333 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_r_finger_2_joint" type="fixed">
    <parent link="l_gripper_r_finger"/>
    <child link="l_gripper_r_finger_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_r_finger_tip_joint" type="fixed">
    <parent link="l_gripper_r_finger"/>
    <child link="l_gripper_r_finger_tip"/>
    <origin xyz="0 -0.01725 0.1127" rpy="0 0 0"/>
  </joint>
  <joint name="left_endpoint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="left_gripper"/>
    <origin xyz="0 0 0.13269999999999998" rpy="0 0 0"/>
  </joint>
  <joint name="left_w0_fixed" type="fixed">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
  </joint>
  <joint name="left_e0_fixed" type="fixed">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
  </joint>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pedestal_2_joint" type="fixed">
    <parent link="pedestal"/>
    <child link="pedestal_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" effort="50" velocity="1.5"/>
  </joint>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="1.5"/>
  </joint>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" effort="50" velocity="1.5"/>
  </joint>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="0 -1.5707963267948966 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
  </joint>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="0 -1.5707963267948966 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" effort="15" velocity="4"/>
  </joint>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <joint name="right_gripper_base" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_l_finger_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_l_finger"/>
    <origin xyz="0 0.069333 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_l_finger_2_joint" type="fixed">
    <parent link="r_gripper_l_finger"/>
    <child link="r_gripper_l_finger_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_l_finger_tip_joint" type="fixed">
    <parent link="r_gripper_l_finger"/>
    <child link="r_gripper_l_finger_tip"/>
    <origin xyz="0 0.01725 0.1127" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_r_finger_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_r_finger"/>
    <origin xyz="0 -0.069333 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_r_finger_2_joint" type="fixed">
    <parent link="r_gripper_r_finger"/>
    <child link="r_gripper_r_finger_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_r_finger_tip_joint" type="fixed">
    <parent link="r_gripper_r_finger"/>
    <child link="r_gripper_r_finger_tip"/>
    <origin xyz="0 -0.01725 0.1127" rpy="0 0 0"/>
  </joint>
  <joint name="right_endpoint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.13269999999999998" rpy="0 0 0"/>
  </joint>
  <joint name="right_w0_fixed" type="fixed">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
  </joint>
  <joint name="right_e0_fixed" type="fixed">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.57079632679 -5.551115123125783e-17 1.57079632679"/>
  </joint>
  <joint name="torso_collision_2_joint" type="fixed">
    <parent link="torso"/>
    <child link="torso_collision_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="torso_collision_3_joint" type="fixed">
    <parent link="torso"/>
    <child link="torso_collision_3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="torso_collision_4_joint" type="fixed">
    <parent link="torso"/>
    <child link="torso_collision_4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="torso_collision_5_joint" type="fixed">
    <parent link="torso"/>
    <child link="torso_collision_5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
