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
        position: -2.8441129901983606
      - joint_name: kuka_arm_1_joint
        position: 1.482610334082703
      - joint_name: kuka_arm_2_joint
        position: 1.670949069414795
      - joint_name: kuka_arm_3_joint
        position: 1.4772989400251508
      - joint_name: kuka_arm_4_joint
        position: 2.704117296225981
      - joint_name: kuka_arm_5_joint
        position: 1.2010159229602466
      - joint_name: kuka_arm_6_joint
        position: 1.8480709004189138
      - joint_name: WRJ2
        position: 0.09833821951001102
      - joint_name: WRJ1
        position: 0.0855605448169742
      - joint_name: FFJ4
        position: 0.3341382524488739
      - joint_name: FFJ3
        position: 0.2795153138813045
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.7788758170575567
      - joint_name: KTHJ5
        position: 0.4835682125293951
      - joint_name: THJ4
        position: 0.8954103332003109
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.8677315702390507
      - joint_name: LFJ5
        position: 0.0007715809266282438
      - joint_name: LFJ4
        position: -0.29492257345693107
      - joint_name: LFJ3
        position: 0.06755749975619071
      - joint_name: LFJ2
        position: 0.8132202732651168
      - joint_name: LFJ1
        position: 0.17409530270965648
      - joint_name: MFJ4
        position: 0.33908365825914055
      - joint_name: MFJ3
        position: 0.22494087600564575
      - joint_name: MFJ2
        position: 0.055587620234781684
      - joint_name: MFJ1
        position: 0.6760505413662773
      - joint_name: RFJ4
        position: -0.3386294128774946
      - joint_name: RFJ3
        position: 0.20017332249797135
      - joint_name: RFJ2
        position: 0.12323924544344356
      - joint_name: RFJ1
        position: 0.6363032955132527
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
