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
        position: 1.518130612102072
      - joint_name: kuka_arm_1_joint
        position: 1.0192993671357742
      - joint_name: kuka_arm_2_joint
        position: -1.7028991055729619
      - joint_name: kuka_arm_3_joint
        position: 1.340672079230551
      - joint_name: kuka_arm_4_joint
        position: 0.7450739092587495
      - joint_name: kuka_arm_5_joint
        position: 0.35770288367748215
      - joint_name: kuka_arm_6_joint
        position: 1.0842863906441353
      - joint_name: WRJ2
        position: 0.04384924039183641
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.025229340723256985
      - joint_name: FFJ3
        position: 0
      - joint_name: FFJ2
        position: 0.2399400804354956
      - joint_name: FFJ1
        position: 0.5260503225461155
      - joint_name: KTHJ5
        position: 1.047
      - joint_name: THJ4
        position: 0.6417557838369891
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.5716571882710715
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.06487457444125755
      - joint_name: LFJ3
        position: 0
      - joint_name: LFJ2
        position: 0.12648038684693455
      - joint_name: LFJ1
        position: 0.7862724500904202
      - joint_name: MFJ4
        position: 0.027548410754800863
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 0.47154237295534673
      - joint_name: MFJ1
        position: 0.43122776690180686
      - joint_name: RFJ4
        position: -0.04640502617728074
      - joint_name: RFJ3
        position: 0
      - joint_name: RFJ2
        position: 0.3525787705169672
      - joint_name: RFJ1
        position: 0.5854017805872003
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
