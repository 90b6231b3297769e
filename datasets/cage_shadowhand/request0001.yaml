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
        position: -0.18081626971501913
      - joint_name: kuka_arm_1_joint
        position: -1.57079632679
      - joint_name: kuka_arm_2_joint
        position: -2.403921779645404
      - joint_name: kuka_arm_3_joint
        position: -1.0955805974489294
      - joint_name: kuka_arm_4_joint
        position: 2.4350022439127796
      - joint_name: kuka_arm_5_joint
        position: 0.6910390478687838
      - joint_name: kuka_arm_6_joint
        position: 1.26541103971635
      - joint_name: WRJ2
        position: -0.009133331141069928
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: -0.0034655054477032918
      - joint_name: FFJ3
        position: 0.030097279988922587
      - joint_name: FFJ2
        position: 0.7374740954453007
      - joint_name: FFJ1
        position: 0
      - joint_name: KTHJ5
        position: -0.5525341739676815
      - joint_name: THJ4
        position: 0.0513122454243915
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: 0.45845488988358507
      - joint_name: THJ1
        position: 0.4527786238477348
      - joint_name: LFJ5
        position: 0.000275494762954933
      - joint_name: LFJ4
        position: 0.003691783787703823
      - joint_name: LFJ3
        position: 0.24187868093927417
      - joint_name: LFJ2
        position: 0
      - joint_name: LFJ1
        position: 0.4688347929354947
      - joint_name: MFJ4
        position: -0.002078282036040262
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 0.9943710019582852
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: 0.003053655407408422
      - joint_name: RFJ3
        position: 0
      - joint_name: RFJ2
        position: 0.835632794390622
      - joint_name: RFJ1
        position: 0
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
