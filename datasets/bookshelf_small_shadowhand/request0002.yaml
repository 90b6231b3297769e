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
        position: 0.4772088097359357
      - joint_name: kuka_arm_1_joint
        position: -0.06746346476592328
      - joint_name: kuka_arm_2_joint
        position: 0.010690212206168453
      - joint_name: kuka_arm_3_joint
        position: 1.7009616287088096
      - joint_name: kuka_arm_4_joint
        position: 1.00840572861652
      - joint_name: kuka_arm_5_joint
        position: 0.9365323241833846
      - joint_name: kuka_arm_6_joint
        position: 1.7319529877036504
      - joint_name: WRJ2
        position: -0.18892071569791485
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.08797210459749856
      - joint_name: FFJ3
        position: 0.07589360232193129
      - joint_name: FFJ2
        position: 0.28085301295631326
      - joint_name: FFJ1
        position: 0.41551432636662367
      - joint_name: KTHJ5
        position: 1.047
      - joint_name: THJ4
        position: 0.6905034934788573
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.4711527102952211
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.11793087670982488
      - joint_name: LFJ3
        position: 0
      - joint_name: LFJ2
        position: 0.14531092748498753
      - joint_name: LFJ1
        position: 0.7450497916182228
      - joint_name: MFJ4
        position: 0.08146953441367477
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 0.7203814912286074
      - joint_name: MFJ1
        position: 0.20616978837670497
      - joint_name: RFJ4
        position: -0.09857766401711585
      - joint_name: RFJ3
        position: 0
      - joint_name: RFJ2
        position: 0.6000589226512923
      - joint_name: RFJ1
        position: 0.376789609955134
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
