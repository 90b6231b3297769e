name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [base_link, ee_link, forearm_link, fts_robotside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]
  entry_values:
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, false, true, true, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false]
    - [false, true, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, true, false, true, false, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, false, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, false, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, false, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, false, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, false, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, false, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, true, false, false, false, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false]
    - [false, false, true, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, true, true, false, true, true, true, true, true, true, true, true, true, false, false, false, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, true, true, false, false, true, false, true]
    - [false, true, false, true, true, true, true, true, true, true, true, true, true, false, false, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.014044107504243043, 0.9419231414653221, 1.1814555312288517]
          orientation: [0, 0, 0.7362507654206216, 0.6767088076991087]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3300397131224941, 0.712160674998251, 1.1814555312288517]
          orientation: [0, 0, 0.7362507654206216, 0.6767088076991087]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.26039336198827207, 0.5612991926035025, 1.1814555312288517]
          orientation: [0, 0, 0.7362507654206216, 0.6767088076991087]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.0563110515444223, 1.0363388620942748, 1.1014555312288516]
          orientation: [0, 0, 0.7362507654206214, 0.6767088076991087]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.4419163260909226, 1.0784040516767255, 1.2514555312288516]
          orientation: [0, 0, 0.7362507654206214, 0.6767088076991087]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [-0.5545384291797673, 0.9942736725118242, 1.2514555312288516]
          orientation: [0, 0, 0.7362507654206214, 0.6767088076991087]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.0563110515444223, 1.0363388620942748, 1.4014555312288515]
          orientation: [0, 0, 0.7362507654206214, 0.6767088076991087]
