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
        position: -1.2345699936849026
      - joint_name: kuka_arm_1_joint
        position: -1.2732260619478055
      - joint_name: kuka_arm_2_joint
        position: 2.259798038949705
      - joint_name: kuka_arm_3_joint
        position: 1.8455792302596579
      - joint_name: kuka_arm_4_joint
        position: -0.011208655862638875
      - joint_name: kuka_arm_5_joint
        position: 0.6929499920080058
      - joint_name: kuka_arm_6_joint
        position: 1.0943171001106036
      - joint_name: WRJ2
        position: -0.5120335335744203
      - joint_name: WRJ1
        position: -0.09120349064295355
      - joint_name: FFJ4
        position: 0.1726047850412268
      - joint_name: FFJ3
        position: 0.35734158499627705
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.6562876105793257
      - joint_name: KTHJ5
        position: 1.047
      - joint_name: THJ4
        position: 1.072074903962504
      - joint_name: THJ3
        position: -0.07013180387227784
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.2920019493339816
      - joint_name: LFJ5
        position: 0.06057021758457245
      - joint_name: LFJ4
        position: -0.3517734314454955
      - joint_name: LFJ3
        position: 0.15033317446690744
      - joint_name: LFJ2
        position: 0.37744032760080215
      - joint_name: LFJ1
        position: 0.6724477445915286
      - joint_name: MFJ4
        position: 0.21366601885386655
      - joint_name: MFJ3
        position: 0.18276812398789277
      - joint_name: MFJ2
        position: 0.3814883429417536
      - joint_name: MFJ1
        position: 0.5336714189696904
      - joint_name: RFJ4
        position: -0.2809164247771558
      - joint_name: RFJ3
        position: 0.09252234659701404
      - joint_name: RFJ2
        position: 0.4167736545650859
      - joint_name: RFJ1
        position: 0.6265638121246556
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
