workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [kuka_arm_0_joint, kuka_arm_1_joint, kuka_arm_2_joint, kuka_arm_3_joint, kuka_arm_4_joint, kuka_arm_5_joint, kuka_arm_6_joint, WRJ2, WRJ1, FFJ4, FFJ3, FFJ2, FFJ1, KTHJ5, THJ4, THJ3, THJ2, THJ1, LFJ5, LFJ4, LFJ3, LFJ2, LFJ1, MFJ4, MFJ3, MFJ2, MFJ1, RFJ4, RFJ3, RFJ2, RFJ1]
    position: [-2.96705972839, 0.9283888936327613, -1.2413346193734922, -0.4330686792339743, 1.885881596281492, 1.4871803814052438, 0.043606416966197, -0.5235987755982988, 0.567564352641708, 0.09781556908455213, 1.4462452348006438, 0, 0.34524396938348445, -1.017036809460277, 0.8890247701982333, 0.2618, -0.060241764458378755, 1.0565318001735888, 0.005785472141697043, -0.10264799948104486, 1.132444878181448, 0.7301058931372657, 0, 0.09774740967922776, 1.5033591599277338, 0.08607532517403257, 0.20141106651390217, -0.09773898800944171, 1.3625523945602092, 0.40377427526489884, 0.02451892344750664]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: kuka_arm_0_joint
        position: -0.6044367777336991
      - joint_name: kuka_arm_1_joint
        position: -1.57079632679
      - joint_name: kuka_arm_2_joint
        position: 0.9786032882370187
      - joint_name: kuka_arm_3_joint
        position: 0.7008831385609255
      - joint_name: kuka_arm_4_joint
        position: 0.8105483770842801
      - joint_name: kuka_arm_5_joint
        position: -1.4273207141947264
      - joint_name: kuka_arm_6_joint
        position: 2.7473113352004503
      - joint_name: WRJ2
        position: -0.20594695295175108
      - joint_name: WRJ1
        position: -0.5162891149692682
      - joint_name: FFJ4
        position: 0.05516066479196552
      - joint_name: FFJ3
        position: 1.5402433469096324
      - joint_name: FFJ2
        position: 0.08323127131594571
      - joint_name: FFJ1
        position: 0.20135728161717575
      - joint_name: KTHJ5
        position: -1.0379522950891806
      - joint_name: THJ4
        position: 0.9532126602119345
      - joint_name: THJ3
        position: 0.2618
      - joint_name: THJ2
        position: -0.1780423854056359
      - joint_name: THJ1
        position: 1.1624141288452496
      - joint_name: LFJ5
        position: 0.00016854077801149725
      - joint_name: LFJ4
        position: -0.05469572440822182
      - joint_name: LFJ3
        position: 1.4481890201357621
      - joint_name: LFJ2
        position: 0.1449103654787968
      - joint_name: LFJ1
        position: 0.23162629274185517
      - joint_name: MFJ4
        position: 0.05468544275646725
      - joint_name: MFJ3
        position: 1.57079632679
      - joint_name: MFJ2
        position: 0.14748251384063954
      - joint_name: MFJ1
        position: 0.1033630093075129
      - joint_name: RFJ4
        position: -0.0551344068239704
      - joint_name: RFJ3
        position: 1.5273577114586563
      - joint_name: RFJ2
        position: 0.21830421523813126
      - joint_name: RFJ1
        position: 0.07916948873880379
planner_id: RRTConnectkConfigDefault
group_name: all_fingers
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
