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
        position: -1.081407253225106
      - joint_name: kuka_arm_1_joint
        position: 0.3252634687726122
      - joint_name: kuka_arm_2_joint
        position: 0.7556654149575833
      - joint_name: kuka_arm_3_joint
        position: 1.756716654778926
      - joint_name: kuka_arm_4_joint
        position: -2.408947786870162
      - joint_name: kuka_arm_5_joint
        position: -0.38357452906729006
      - joint_name: kuka_arm_6_joint
        position: -0.8927646690441134
      - joint_name: WRJ2
        position: -0.18311947542892992
      - joint_name: WRJ1
        position: 0.024803809841926816
      - joint_name: FFJ4
        position: 0.15540107401627995
      - joint_name: FFJ3
        position: 0.5514937267719903
      - joint_name: FFJ2
        position: 0.02017666975756826
      - joint_name: FFJ1
        position: 0.5367797563141296
      - joint_name: KTHJ5
        position: 0.2978379170879294
      - joint_name: THJ4
        position: 1.1701811081270415
      - joint_name: THJ3
        position: -0.05558341213532511
      - joint_name: THJ2
        position: -0.5237
      - joint_name: THJ1
        position: 0.6678003592474072
      - joint_name: LFJ5
        position: 0.15065506926182126
      - joint_name: LFJ4
        position: -0.31485871881003596
      - joint_name: LFJ3
        position: 0.1648328350551409
      - joint_name: LFJ2
        position: 0.3993078756129732
      - joint_name: LFJ1
        position: 0.5518321786568181
      - joint_name: MFJ4
        position: 0.351027826154862
      - joint_name: MFJ3
        position: 0.6328054819085126
      - joint_name: MFJ2
        position: 0.41443547674071524
      - joint_name: MFJ1
        position: 0.3581669899065842
      - joint_name: RFJ4
        position: -0.23468620905469123
      - joint_name: RFJ3
        position: 0.3824121367526917
      - joint_name: RFJ2
        position: 0.27539208936454274
      - joint_name: RFJ1
        position: 0.6116243515087099
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
