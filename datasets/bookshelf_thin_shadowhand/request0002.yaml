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
        position: 1.3046180993408918
      - joint_name: kuka_arm_2_joint
        position: 1.6967373304285824
      - joint_name: kuka_arm_3_joint
        position: 0.9375743909038572
      - joint_name: kuka_arm_4_joint
        position: -0.20975699075278098
      - joint_name: kuka_arm_5_joint
        position: -0.43098920252931017
      - joint_name: kuka_arm_6_joint
        position: -1.4375252868044148
      - joint_name: WRJ2
        position: 0.17453292519943295
      - joint_name: WRJ1
        position: 0.37838714452697747
      - joint_name: FFJ4
        position: 0.34651937591308335
      - joint_name: FFJ3
        position: 0
      - joint_name: FFJ2
        position: 0.020566517043927944
      - joint_name: FFJ1
        position: 0.8194474852223637
      - joint_name: KTHJ5
        position: 0.8596367735090823
      - joint_name: THJ4
        position: 1.100332405543803
      - joint_name: THJ3
        position: 0.11888328143280644
      - joint_name: THJ2
        position: -0.4407976666884602
      - joint_name: THJ1
        position: 0.4329829147388743
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.36975500332656813
      - joint_name: LFJ3
        position: 0.030779797607113274
      - joint_name: LFJ2
        position: 0.20224312502587088
      - joint_name: LFJ1
        position: 0.5454456721656152
      - joint_name: MFJ4
        position: 0.37094766409330043
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 0.2279062047908775
      - joint_name: MFJ1
        position: 0.5867514967781723
      - joint_name: RFJ4
        position: -0.3652159452310021
      - joint_name: RFJ3
        position: 0.06209075103505611
      - joint_name: RFJ2
        position: 0.05107453947038447
      - joint_name: RFJ1
        position: 0.6862080877584321
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
