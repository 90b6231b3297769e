<?xml version="1.0"?>
<!-- written by mbm robot fit-primitives from baxter.yaml -->
<robot name="baxter">
  <link name="base">
  </link>
  <link name="torso">
    <visual>
      <origin xyz="-0.0017 0.000286 -0.037363" rpy="0 0 0"/>
      <geometry><cylinder length="0.050892" radius="0.182904"/></geometry>
      <material name="torso_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.054786 -9.8e-05 0.125609" rpy="0 0 0"/>
      <geometry><cylinder length="0.279053" radius="0.209788"/></geometry>
      <material name="torso_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.115644 2.8e-05 0.38529" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.206267" radius="0.209665"/></geometry>
      <material name="torso_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.054578 0 0.424085" rpy="0 0 0"/>
      <geometry><box size="0.138178 0.139628 0.321901"/></geometry>
      <material name="torso_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0017 0.000286 -0.037363" rpy="0 0 0"/>
      <geometry><cylinder length="0.050892" radius="0.182904"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.054786 -9.8e-05 0.125609" rpy="0 0 0"/>
      <geometry><cylinder length="0.279053" radius="0.209788"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.115644 2.8e-05 0.38529" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.206267" radius="0.209665"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.054578 0 0.424085" rpy="0 0 0"/>
      <geometry><box size="0.138178 0.139628 0.321901"/></geometry>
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
      <origin xyz="0.064027 -0.259027 0.123475" rpy="0 0 0"/>
      <geometry><cylinder length="0.142001" radius="0.078002"/></geometry>
      <material name="torso_collision_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.006982 -0.22067 0.123475" rpy="0 0 -0.495273"/>
      <geometry><box size="0.023287 0.065883 0.142001"/></geometry>
      <material name="torso_collision_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.104209 -0.187065 0.123475" rpy="0 0 -0.50924"/>
      <geometry><box size="0.070772 0.029049 0.142001"/></geometry>
      <material name="torso_collision_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.038505 -0.165056 0.123475" rpy="0 0 0.300724"/>
      <geometry><box size="0.122156 0.051809 0.142001"/></geometry>
      <material name="torso_collision_2_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.064027 -0.259027 0.123475" rpy="0 0 0"/>
      <geometry><cylinder length="0.142001" radius="0.078002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.006982 -0.22067 0.123475" rpy="0 0 -0.495273"/>
      <geometry><box size="0.023287 0.065883 0.142001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.104209 -0.187065 0.123475" rpy="0 0 -0.50924"/>
      <geometry><box size="0.070772 0.029049 0.142001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.038505 -0.165056 0.123475" rpy="0 0 0.300724"/>
      <geometry><box size="0.122156 0.051809 0.142001"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_3">
    <visual>
      <origin xyz="0.064027 0.259027 0.123475" rpy="0 0 0"/>
      <geometry><cylinder length="0.142001" radius="0.078002"/></geometry>
      <material name="torso_collision_3_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.045662 0.186656 0.123475" rpy="0 0 -0.248523"/>
      <geometry><box size="0.144378 0.092635 0.142001"/></geometry>
      <material name="torso_collision_3_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.064027 0.259027 0.123475" rpy="0 0 0"/>
      <geometry><cylinder length="0.142001" radius="0.078002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.045662 0.186656 0.123475" rpy="0 0 -0.248523"/>
      <geometry><box size="0.144378 0.092635 0.142001"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_4">
    <visual>
      <origin xyz="-0.105913 -0.189704 0.015461" rpy="-2.242936 1.139604 -1.851178"/>
      <geometry><cylinder length="0.150367" radius="0.026209"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.105894 0.189693 0.015447" rpy="2.242245 1.139878 1.85062"/>
      <geometry><cylinder length="0.150324" radius="0.0262"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.156734 2.5e-05 0.287662" rpy="-0.00011 0.00246 0"/>
      <geometry><box size="0.044101 0.452874 0.483744"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.140821 0 0.571404" rpy="0 0.483361 0"/>
      <geometry><box size="0.056262 0.396097 0.105093"/></geometry>
      <material name="torso_collision_4_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.105913 -0.189704 0.015461" rpy="-2.242936 1.139604 -1.851178"/>
      <geometry><cylinder length="0.150367" radius="0.026209"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.105894 0.189693 0.015447" rpy="2.242245 1.139878 1.85062"/>
      <geometry><cylinder length="0.150324" radius="0.0262"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.156734 2.5e-05 0.287662" rpy="-0.00011 0.00246 0"/>
      <geometry><box size="0.044101 0.452874 0.483744"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.140821 0 0.571404" rpy="0 0.483361 0"/>
      <geometry><box size="0.056262 0.396097 0.105093"/></geometry>
    </collision>
  </link>
  <link name="torso_collision_5">
    <visual>
      <origin xyz="-0.006624 -0.172301 0.186296" rpy="-1.581276 1.312203 -1.322348"/>
      <geometry><cylinder length="0.31154" radius="0.019855"/></geometry>
      <material name="torso_collision_5_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.172778 -0.063151 0.185299" rpy="0.004643 -0.01178 -0.278652"/>
      <geometry><box size="0.053991 0.17295 0.034965"/></geometry>
      <material name="torso_collision_5_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.00965 0.167653 0.185936" rpy="-0.415045 -0.00128 -0.228196"/>
      <geometry><box size="0.308629 0.036224 0.031793"/></geometry>
      <material name="torso_collision_5_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.166907 0.081534 0.185737" rpy="0.004767 0.010003 0.321315"/>
      <geometry><box size="0.051293 0.142468 0.034881"/></geometry>
      <material name="torso_collision_5_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.006624 -0.172301 0.186296" rpy="-1.581276 1.312203 -1.322348"/>
      <geometry><cylinder length="0.31154" radius="0.019855"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.172778 -0.063151 0.185299" rpy="0.004643 -0.01178 -0.278652"/>
      <geometry><box size="0.053991 0.17295 0.034965"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00965 0.167653 0.185936" rpy="-0.415045 -0.00128 -0.228196"/>
      <geometry><box size="0.308629 0.036224 0.031793"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.166907 0.081534 0.185737" rpy="0.004767 0.010003 0.321315"/>
      <geometry><box size="0.051293 0.142468 0.034881"/></geometry>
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
