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
        position: -2.4244987232936017
      - joint_name: kuka_arm_1_joint
        position: 1.2468200868724368
      - joint_name: kuka_arm_2_joint
        position: -2.4906304986708063
      - joint_name: kuka_arm_3_joint
        position: 1.67887753144306
      - joint_name: kuka_arm_4_joint
        position: 2.4424292971615786
      - joint_name: kuka_arm_5_joint
        position: -1.2992571690784105
      - joint_name: kuka_arm_6_joint
        position: -2.167718039707113
      - joint_name: WRJ2
        position: -0.48748602430524546
      - joint_name: WRJ1
        position: -0.6819788783683658
      - joint_name: FFJ4
        position: 0.1005179269888951
      - joint_name: FFJ3
        position: 0.9894331819380044
      - joint_name: FFJ2
        position: 0.12415121578294104
      - joint_name: FFJ1
        position: 0
      - joint_name: KTHJ5
        position: -0.9914597560045925
      - joint_name: THJ4
        position: 0.3165609708824646
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: 0.5237
      - joint_name: THJ1
        position: 0.6507264047586687
      - joint_name: LFJ5
        position: 0.0038676352017666723
      - joint_name: LFJ4
        position: -0.09179613182853949
      - joint_name: LFJ3
        position: 1.0287461211417712
      - joint_name: LFJ2
        position: 0.002090136934049181
      - joint_name: LFJ1
        position: 0.07762215544691789
      - joint_name: MFJ4
        position: 0.10432283469700426
      - joint_name: MFJ3
        position: 1.0332322731261883
      - joint_name: MFJ2
        position: 0.08772893856619901
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.09675026324493688
      - joint_name: RFJ3
        position: 1.1078557796621082
      - joint_name: RFJ2
        position: 0.004366298879274217
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
