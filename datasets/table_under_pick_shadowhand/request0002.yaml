workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [-0.11757910295725826, -1.57079632679, 0.7986975524745951, 1.724010686745077, 2.5984478127205595, 0.5014053702511132, -0.22081790915016866, -0.07259025673523234, 0.610094353982944, 0.025513026795117334, 1.4899371597495823, 0.17633444487499972, 0.12645935146096307, -0.9181339780813227, 1.1344876438958065, 0.10358719450439507, -0.38066221011818724, 1.2659165190361394, 0.0004926405789302131, -0.024971002790644625, 1.431801318917759, 0.0692492090701618, 0.291386972932385, 0.025323784514824102, 1.5686011842150889, 0.1400470086642889, 0.08408237755457187, -0.02538948847207792, 1.570452722874964, 0, 0.22310980452688656]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: 1.2922812440280902
      - joint_name: kuka_arm_1_joint
        position: -0.9175171487252655
      - joint_name: kuka_arm_2_joint
        position: -0.19334191377213966
      - joint_name: kuka_arm_3_joint
        position: 0.8974795407034626
      - joint_name: kuka_arm_4_joint
        position: -1.3720371432693517
      - joint_name: kuka_arm_5_joint
        position: -1.218365003490031
      - joint_name: kuka_arm_6_joint
        position: -1.363831994034197
      - joint_name: WRJ2
        position: 0.11518298149654461
      - joint_name: WRJ1
        position: -0.7023835253951972
      - joint_name: FFJ4
        position: -0.003119284892337766
      - joint_name: FFJ3
        position: 1.4932526110971533
      - joint_name: FFJ2
        position: 0
      - joint_name: FFJ1
        position: 0.265380933740938
      - joint_name: KTHJ5
        position: -0.7826546114562396
      - joint_name: THJ4
        position: 1.1396942685462967
      - joint_name: THJ3
        position: 0.1017802429740634
      - joint_name: THJ2
        position: -0.5220944992711017
      - joint_name: THJ1
        position: 1.290172005257531
      - joint_name: LFJ5
        position: 0.00240924964434513
      - joint_name: LFJ4
        position: 0.004223984897356287
      - joint_name: LFJ3
        position: 1.3686823497778324
      - joint_name: LFJ2
        position: 8.561063501501265e-05
      - joint_name: LFJ1
        position: 0.387570167477364
      - joint_name: MFJ4
        position: -0.003941520021894698
      - joint_name: MFJ3
        position: 1.5496204745004827
      - joint_name: MFJ2
        position: 0
      - joint_name: MFJ1
        position: 0.2086915535040228
      - joint_name: RFJ4
        position: 0.0044751355946104285
      - joint_name: RFJ3
        position: 1.4109490368950708
      - joint_name: RFJ2
        position: 0.22466354840736116
      - joint_name: RFJ1
        position: 0.12210030299303712
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
