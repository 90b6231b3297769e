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
        position: -1.703758846186625
      - joint_name: kuka_arm_1_joint
        position: 1.0206243743174623
      - joint_name: kuka_arm_2_joint
        position: -0.7330642386079802
      - joint_name: kuka_arm_3_joint
        position: -1.8720348780140545
      - joint_name: kuka_arm_4_joint
        position: 2.96705972839
      - joint_name: kuka_arm_5_joint
        position: 1.70439510239
      - joint_name: kuka_arm_6_joint
        position: 2.017244849729712
      - joint_name: WRJ2
        position: -0.4426788498748723
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.08838787583744467
      - joint_name: FFJ3
        position: 1.119288761389747
      - joint_name: FFJ2
        position: 0.03501092992420075
      - joint_name: FFJ1
        position: 0.03276958714570976
      - joint_name: KTHJ5
        position: -1.047
      - joint_name: THJ4
        position: 0.42920907331765445
      - joint_name: THJ3
        position: 0.2057473304143388
      - joint_name: THJ2
        position: 0.5237
      - joint_name: THJ1
        position: 0.682257012669543
      - joint_name: LFJ5
        position: 0.0006283289297466105
      - joint_name: LFJ4
        position: -0.08819854614973358
      - joint_name: LFJ3
        position: 1.0997897369929015
      - joint_name: LFJ2
        position: 0.003613661922887796
      - joint_name: LFJ1
        position: 0.08326006965520465
      - joint_name: MFJ4
        position: 0.08849853928945835
      - joint_name: MFJ3
        position: 1.2157805621424407
      - joint_name: MFJ2
        position: 0
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.0883811512322405
      - joint_name: RFJ3
        position: 1.186288917377621
      - joint_name: RFJ2
        position: 0
      - joint_name: RFJ1
        position: 0.0009619049995256423
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
