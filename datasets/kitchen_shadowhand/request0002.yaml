workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [0.1077037020698742, -0.9428907178078909, 1.8466304071144983, 0.038830811777100654, -0.6711919190837893, -0.8566687065598397, -2.6597341852240786, -0.3238286498515029, -0.714626719948683, 0.4363323129985824, 0.9113907902860161, 0.25687723839609344, 1.1085230372296182, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: -1.1005652028513593
      - joint_name: kuka_arm_1_joint
        position: -1.324547005989498
      - joint_name: kuka_arm_2_joint
        position: 0.7438691770715186
      - joint_name: kuka_arm_3_joint
        position: 1.6958230999739041
      - joint_name: kuka_arm_4_joint
        position: -2.61318815346191
      - joint_name: kuka_arm_5_joint
        position: -0.25910941058920245
      - joint_name: kuka_arm_6_joint
        position: -1.5696028784962839
      - joint_name: WRJ2
        position: -0.2656593825800341
      - joint_name: WRJ1
        position: 0.010256891666447412
      - joint_name: FFJ4
        position: 0.4363323129985824
      - joint_name: FFJ3
        position: 0.8383789360835291
      - joint_name: FFJ2
        position: 0.7128744739155023
      - joint_name: FFJ1
        position: 1.57079632679
planner_id: RRTConnectkConfigDefault
group_name: finger_ff
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
