workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: -0.5586132510452761
      - joint_name: kuka_arm_1_joint
        position: -1.57079632679
      - joint_name: kuka_arm_2_joint
        position: 0.17491236057861337
      - joint_name: kuka_arm_3_joint
        position: 0.5973335859445956
      - joint_name: kuka_arm_4_joint
        position: -0.880188147575302
      - joint_name: kuka_arm_5_joint
        position: 1.078429246884697
      - joint_name: kuka_arm_6_joint
        position: 1.7892709819938124
      - joint_name: WRJ2
        position: -0.5235987755982988
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.07798569844398812
      - joint_name: FFJ3
        position: 1.344683369744014
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0
      - joint_name: KTHJ5
        position: -0.9991236247876556
      - joint_name: THJ4
        position: 0.9028405834480584
      - joint_name: THJ3
        position: -0.2618
      - joint_name: THJ2
        position: 0.5237
      - joint_name: THJ1
        position: 0.5631802448857163
      - joint_name: LFJ5
        position: 0.011050236464409077
      - joint_name: LFJ4
        position: -0.07527275529830345
      - joint_name: LFJ3
        position: 1.2809288419108895
      - joint_name: LFJ2
        position: 0
      - joint_name: LFJ1
        position: 0
      - joint_name: MFJ4
        position: 0.07934860557092302
      - joint_name: MFJ3
        position: 1.4357712475741764
      - joint_name: MFJ2
        position: 0
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.07865456801959637
      - joint_name: RFJ3
        position: 1.3965087146022386
      - joint_name: RFJ2
        position: 0
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
