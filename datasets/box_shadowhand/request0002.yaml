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
        position: -2.2022132134130272
      - joint_name: kuka_arm_1_joint
        position: 1.0377988339287225
      - joint_name: kuka_arm_2_joint
        position: 0.4932039695475523
      - joint_name: kuka_arm_3_joint
        position: -1.7813553432434526
      - joint_name: kuka_arm_4_joint
        position: -2.965988069947147
      - joint_name: kuka_arm_5_joint
        position: 1.1713044180110783
      - joint_name: kuka_arm_6_joint
        position: 1.0974471646602488
      - joint_name: WRJ2
        position: -0.1057301374969557
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.010762190596154598
      - joint_name: FFJ3
        position: 0
      - joint_name: FFJ2
        position: 0.8268523301198218
      - joint_name: FFJ1
        position: 0
      - joint_name: KTHJ5
        position: -0.5484215543665024
      - joint_name: THJ4
        position: 0.03042843796900098
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: 0.42809431172681833
      - joint_name: THJ1
        position: 0.5085967688458175
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.008468509477533063
      - joint_name: LFJ3
        position: 0.22757281648822408
      - joint_name: LFJ2
        position: 0.05986206011924232
      - joint_name: LFJ1
        position: 0.42940353420800825
      - joint_name: MFJ4
        position: 0.010603983936696128
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 1.0486282165871852
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.009321374245651937
      - joint_name: RFJ3
        position: 0
      - joint_name: RFJ2
        position: 0.8317399719417214
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
