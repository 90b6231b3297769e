workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [0.13541129579289424, -0.8300717150790077, -2.1251409980794973, -0.26649916766383847, -2.883480304345667, -0.9838677941611044, -2.621859993012739, -0.002756863839602511, -0.5457538425819258, 0.3744286357248615, 0.5461396970894159, 0.6880746526340924, 0.9184393386855547, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: -1.3642773406332285
      - joint_name: kuka_arm_1_joint
        position: -1.57079632679
      - joint_name: kuka_arm_2_joint
        position: -2.2605249089808694
      - joint_name: kuka_arm_3_joint
        position: -1.8847043315252223
      - joint_name: kuka_arm_4_joint
        position: -0.614367025471901
      - joint_name: kuka_arm_5_joint
        position: -0.28136130878426985
      - joint_name: kuka_arm_6_joint
        position: -0.4818859312076547
      - joint_name: WRJ2
        position: -0.5235987755982988
      - joint_name: WRJ1
        position: -0.0027196077839910654
      - joint_name: FFJ4
        position: 0.4363323129985824
      - joint_name: FFJ3
        position: 0.3573451347818563
      - joint_name: FFJ2
        position: 1.3140850433693791
      - joint_name: FFJ1
        position: 0.9948548387366954
planner_id: RRTConnectkConfigDefault
group_name: finger_ff
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
