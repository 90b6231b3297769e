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
        position: -2.001181740440428
      - joint_name: kuka_arm_1_joint
        position: 1.2805359431111987
      - joint_name: kuka_arm_2_joint
        position: 0.0021928292001017757
      - joint_name: kuka_arm_3_joint
        position: -1.7175714481023163
      - joint_name: kuka_arm_4_joint
        position: -1.8128121103830652
      - joint_name: kuka_arm_5_joint
        position: 1.6183638026874438
      - joint_name: kuka_arm_6_joint
        position: 2.9006212501585487
      - joint_name: WRJ2
        position: 0.17453292519943295
      - joint_name: WRJ1
        position: -0.2807084748246912
      - joint_name: FFJ4
        position: 0.4363323129985824
      - joint_name: FFJ3
        position: 0.38524933156847485
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.8722671274622483
      - joint_name: KTHJ5
        position: 0.6030504089152238
      - joint_name: THJ4
        position: 1.073677147474738
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.8511702828213656
      - joint_name: LFJ5
        position: 0.009398611573316947
      - joint_name: LFJ4
        position: -0.4363323129985824
      - joint_name: LFJ3
        position: 0.3003439784340857
      - joint_name: LFJ2
        position: 1.0712553229842696
      - joint_name: LFJ1
        position: 0
      - joint_name: MFJ4
        position: 0.4363323129985824
      - joint_name: MFJ3
        position: 0.254228359247597
      - joint_name: MFJ2
        position: 0.31106355070538444
      - joint_name: MFJ1
        position: 0.4819750802265041
      - joint_name: RFJ4
        position: -0.4363323129985824
      - joint_name: RFJ3
        position: 0.26270792533599885
      - joint_name: RFJ2
        position: 0.4284265125105281
      - joint_name: RFJ1
        position: 0.29527248005591583
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
