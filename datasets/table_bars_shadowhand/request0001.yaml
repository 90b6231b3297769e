workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [-2.96705972839, 0.9230958077713933, -1.2783602193061008, -0.48780854944516105, -1.3202933022490804, -1.4073561705309667, 2.96705972839, -0.5235987755982988, 0.6108652381980153, 0.13692616397033686, 1.4468841136268304, 0.18805803353114584, 0.1648037669891831, -1.047, 0.9708215236422948, 0.18280291892354486, 0.1430501931070075, 0.931135153110974, 0.001146230171094895, -0.13815074147153494, 1.396708845845901, 0.4119133147262597, 0, 0.13690250195141596, 1.5344740654782902, 0.23938898616707058, 0.02588599813783819, -0.13810596588965024, 1.5058212841300391, 0.3025771071406528, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: -0.6292105320608309
      - joint_name: kuka_arm_1_joint
        position: -1.57079632679
      - joint_name: kuka_arm_2_joint
        position: -1.7006055518302694
      - joint_name: kuka_arm_3_joint
        position: -0.6821266961043941
      - joint_name: kuka_arm_4_joint
        position: -0.5320092537316764
      - joint_name: kuka_arm_5_joint
        position: 1.451026669050895
      - joint_name: kuka_arm_6_joint
        position: -0.024848317549566037
      - joint_name: WRJ2
        position: 0.014893564490976282
      - joint_name: WRJ1
        position: 0.3644226811899368
      - joint_name: FFJ4
        position: 0.041961305233082086
      - joint_name: FFJ3
        position: 1.4499887109803995
      - joint_name: FFJ2
        position: 0.346227413963979
      - joint_name: FFJ1
        position: 0.04159900792092026
      - joint_name: KTHJ5
        position: -1.047
      - joint_name: THJ4
        position: 0.9981828791453068
      - joint_name: THJ3
        position: 0.24070991687406126
      - joint_name: THJ2
        position: -0.2503993605076118
      - joint_name: THJ1
        position: 1.2400151220280466
      - joint_name: LFJ5
        position: 0.0002781319159065633
      - joint_name: LFJ4
        position: -0.04149073907335395
      - joint_name: LFJ3
        position: 1.396908857575263
      - joint_name: LFJ2
        position: 0.27765129388819376
      - joint_name: LFJ1
        position: 0.1630843874899096
      - joint_name: MFJ4
        position: 0.04197160885663226
      - joint_name: MFJ3
        position: 1.5397244407786506
      - joint_name: MFJ2
        position: 0.2983018136557982
      - joint_name: MFJ1
        position: 0
      - joint_name: RFJ4
        position: -0.04242446530726929
      - joint_name: RFJ3
        position: 1.4911088199832696
      - joint_name: RFJ2
        position: 0.31539585409295195
      - joint_name: RFJ1
        position: 0.03131234439128709
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
