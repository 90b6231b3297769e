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
        position: 2.8393929565507716
      - joint_name: kuka_arm_1_joint
        position: 1.538224323990738
      - joint_name: kuka_arm_2_joint
        position: -0.22621380117117054
      - joint_name: kuka_arm_3_joint
        position: 2.09439510239
      - joint_name: kuka_arm_4_joint
        position: -2.6086449078746483
      - joint_name: kuka_arm_5_joint
        position: -1.0308840300822513
      - joint_name: kuka_arm_6_joint
        position: 2.96705972839
      - joint_name: WRJ2
        position: -0.5235987755982988
      - joint_name: WRJ1
        position: -0.724385551285273
      - joint_name: FFJ4
        position: 0.32312672509969165
      - joint_name: FFJ3
        position: 0.41854078295603336
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.6229730417336757
      - joint_name: KTHJ5
        position: 0.4758532838822056
      - joint_name: THJ4
        position: 0.8767780928506652
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.44921278437796325
      - joint_name: THJ1
        position: 0.40837029517680895
      - joint_name: LFJ5
        position: 0.0005147595005578266
      - joint_name: LFJ4
        position: -0.32624393262875045
      - joint_name: LFJ3
        position: 0.3603456229483
      - joint_name: LFJ2
        position: 0.5794376319207284
      - joint_name: LFJ1
        position: 0.16302620902097295
      - joint_name: MFJ4
        position: 0.35164331883812544
      - joint_name: MFJ3
        position: 0.5201897469504766
      - joint_name: MFJ2
        position: 0
      - joint_name: MFJ1
        position: 0.6450431926714553
      - joint_name: RFJ4
        position: -0.353353826736662
      - joint_name: RFJ3
        position: 0.5339304900932316
      - joint_name: RFJ2
        position: 0
      - joint_name: RFJ1
        position: 0.6516489109948763
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
