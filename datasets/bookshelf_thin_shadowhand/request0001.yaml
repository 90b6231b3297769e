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
        position: 1.3557012978571354
      - joint_name: kuka_arm_1_joint
        position: 0.8530570655195273
      - joint_name: kuka_arm_2_joint
        position: -1.443699735367599
      - joint_name: kuka_arm_3_joint
        position: 1.1544104200503154
      - joint_name: kuka_arm_4_joint
        position: 0.6370973703527835
      - joint_name: kuka_arm_5_joint
        position: 0.4799177858330041
      - joint_name: kuka_arm_6_joint
        position: 0.9516407326729096
      - joint_name: WRJ2
        position: -0.2120048239167791
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: 0.13031390716200833
      - joint_name: FFJ3
        position: 0.11040843413312754
      - joint_name: FFJ2
        position: 0.27154103708331107
      - joint_name: FFJ1
        position: 0.43261309668802395
      - joint_name: KTHJ5
        position: 1.0182088500708988
      - joint_name: THJ4
        position: 0.6096764609877016
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.3367326827286978
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: -0.14191028486167157
      - joint_name: LFJ3
        position: 0
      - joint_name: LFJ2
        position: 0.2146852668482
      - joint_name: LFJ1
        position: 0.6890163786678721
      - joint_name: MFJ4
        position: 0.12391901343968467
      - joint_name: MFJ3
        position: 0
      - joint_name: MFJ2
        position: 0.44684882261058395
      - joint_name: MFJ1
        position: 0.3692396303286282
      - joint_name: RFJ4
        position: -0.12795425509293956
      - joint_name: RFJ3
        position: 0
      - joint_name: RFJ2
        position: 0.3924089916040687
      - joint_name: RFJ1
        position: 0.4866338823747567
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
