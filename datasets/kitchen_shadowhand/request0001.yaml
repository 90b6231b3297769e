workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [0.6617270834485892, -1.007847694720541, -1.9354682254828697, 0.557980538529218, 2.2284523790649593, -1.0170795602267886, -2.3576520385743445, -0.5235987755982988, 0.07234073245676963, 0.4363323129985824, 1.2819724449925174, 0.45009777688464203, 0.0820350873457975, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: 1.7520043803987342
      - joint_name: kuka_arm_1_joint
        position: 1.57079632679
      - joint_name: kuka_arm_2_joint
        position: 0.8767212340839682
      - joint_name: kuka_arm_3_joint
        position: -1.706739364207605
      - joint_name: kuka_arm_4_joint
        position: -1.0776685568476976
      - joint_name: kuka_arm_5_joint
        position: 0.11805367083059298
      - joint_name: kuka_arm_6_joint
        position: 0.05293154977752095
      - joint_name: WRJ2
        position: -0.31606847542434846
      - joint_name: WRJ1
        position: 0.2410710874907247
      - joint_name: FFJ4
        position: 0.3827944442115648
      - joint_name: FFJ3
        position: 0.6840724884502393
      - joint_name: FFJ2
        position: 0.8023968438672157
      - joint_name: FFJ1
        position: 0.9322286951950858
planner_id: RRTConnectkConfigDefault
group_name: finger_ff
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
