workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [0.02109744441994293, -1.3534708219281184, -0.4158758878046491, 1.3472758526150543, -1.5704419964814678, 1.5833444565502317, -1.172809953030688, -0.1470013144361354, 0.1827941120358741, -0.006595690074928717, 1.5120648742493563, 0.13908876370804588, 0.13448008332778585, -0.8407589381888044, 1.2110619303481576, 0.04956219363892273, -0.5237, 1.3359402754622207, 0.0023253003617925093, 0.006904496090597317, 1.4065648556470713, 0.07762204472745739, 0.3005214118487311, -0.00689268554053131, 1.5612545543529623, 0.15685719474558557, 0.06751552610176818, 0.006864807114736901, 1.5046751989537896, 0.15171952709031367, 0.12922963530665443]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: 2.96705972839
      - joint_name: kuka_arm_1_joint
        position: 1.0581037310499377
      - joint_name: kuka_arm_2_joint
        position: -2.128378117179495
      - joint_name: kuka_arm_3_joint
        position: 0.6468848458172913
      - joint_name: kuka_arm_4_joint
        position: 0.9727229324312427
      - joint_name: kuka_arm_5_joint
        position: 1.1562518345040491
      - joint_name: kuka_arm_6_joint
        position: 1.3962354223963147
      - joint_name: WRJ2
        position: 0.17453292519943295
      - joint_name: WRJ1
        position: -0.7853981633974483
      - joint_name: FFJ4
        position: -0.019783070933885503
      - joint_name: FFJ3
        position: 1.1365749553448496
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.4826669803669562
      - joint_name: KTHJ5
        position: -0.4186927702039569
      - joint_name: THJ4
        position: 0.8545489338051194
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 1.0892017748223668
      - joint_name: LFJ5
        position: 0
      - joint_name: LFJ4
        position: 0.017380288691223215
      - joint_name: LFJ3
        position: 1.0106382871343569
      - joint_name: LFJ2
        position: 0
      - joint_name: LFJ1
        position: 0.5579898201756142
      - joint_name: MFJ4
        position: -0.017497243907597018
      - joint_name: MFJ3
        position: 1.1693879593190841
      - joint_name: MFJ2
        position: 0
      - joint_name: MFJ1
        position: 0.4039199906098039
      - joint_name: RFJ4
        position: 0.016946687836373348
      - joint_name: RFJ3
        position: 0.9601908456570619
      - joint_name: RFJ2
        position: 0.4122185289884924
      - joint_name: RFJ1
        position: 0.1732261235360215
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
