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
        position: -2.96705972839
      - joint_name: kuka_arm_1_joint
        position: 1.57079632679
      - joint_name: kuka_arm_2_joint
        position: 2.818507529182882
      - joint_name: kuka_arm_3_joint
        position: 0.8733408731520557
      - joint_name: kuka_arm_4_joint
        position: 0.39156554309766867
      - joint_name: kuka_arm_5_joint
        position: 1.2949312179223862
      - joint_name: kuka_arm_6_joint
        position: 1.7273632668807908
      - joint_name: WRJ2
        position: 0.10644634114222858
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.04320322457945265
      - joint_name: FFJ3
        position: 1.1820913728511284
      - joint_name: FFJ2
        position: 0.02144776125401336
      - joint_name: FFJ1
        position: 0.009210527822747975
      - joint_name: KTHJ5
        position: -1.0465577081351853
      - joint_name: THJ4
        position: 0.5777877974741719
      - joint_name: THJ3
        position: 0.07355465567066231
      - joint_name: THJ2
        position: 0.5064872774499959
      - joint_name: THJ1
        position: 0.6466172329419737
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.044075770999281574
      - joint_name: LFJ3
        position: 1.099109937652268
      - joint_name: LFJ2
        position: 0.04150167220887738
      - joint_name: LFJ1
        position: 0.07092499482475417
      - joint_name: MFJ4
        position: 0.04097034644521047
      - joint_name: MFJ3
        position: 1.1520761007795948
      - joint_name: MFJ2
        position: 0.2582452054492172
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.04349492261492709
      - joint_name: RFJ3
        position: 1.0694380341345242
      - joint_name: RFJ2
        position: 0.3492360077325376
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
