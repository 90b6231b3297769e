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
        position: 2.9622218416218606
      - joint_name: kuka_arm_1_joint
        position: 0.9850717725631736
      - joint_name: kuka_arm_2_joint
        position: 0.24020269660498797
      - joint_name: kuka_arm_3_joint
        position: -1.7473915426046025
      - joint_name: kuka_arm_4_joint
        position: -0.7850287469837831
      - joint_name: kuka_arm_5_joint
        position: -1.1350198316712932
      - joint_name: kuka_arm_6_joint
        position: -1.4207834582993129
      - joint_name: WRJ2
        position: -0.5235987755982988
      - joint_name: WRJ1
        position: -0.765298266272993
      - joint_name: FFJ4
        position: -0.019319643655638923
      - joint_name: FFJ3
        position: 0.24844995920736201
      - joint_name: FFJ2
        position: 0.5948637298300598
      - joint_name: FFJ1
        position: 0
      - joint_name: KTHJ5
        position: -0.5955518222046963
      - joint_name: THJ4
        position: 0.1002742869637224
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: 0.4796825545102797
      - joint_name: THJ1
        position: 0.4512664089281219
      - joint_name: LFJ5
        position: 0.006459580464247942
      - joint_name: LFJ4
        position: 0.015058913028258979
      - joint_name: LFJ3
        position: 0.39035933781673243
      - joint_name: LFJ2
        position: 0
      - joint_name: LFJ1
        position: 0.38302979197081566
      - joint_name: MFJ4
        position: -0.02034555012220575
      - joint_name: MFJ3
        position: 0.1849340046407976
      - joint_name: MFJ2
        position: 0.7651338279505706
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: 0.0197838234752318
      - joint_name: RFJ3
        position: 0.2604197087115615
      - joint_name: RFJ2
        position: 0.5548965225013279
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
