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
        - position: [0.5698488501268985, 0.800422346520195, 0.9778998031059081]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6890264388986735, 0.4942041029021558, 0.9778998031059081]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.14931873005924612, 0.5876809614270532, 0.9778998031059081]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5202428742369614, 0.9474756591119207, 0.897899803105908]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.9477351516570407, 0.6881489293939951, 1.047899803105908]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.09275059681688208, 1.206802388829846, 1.047899803105908]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5202428742369614, 0.9474756591119207, 1.1978998031059078]
          orientation: [0, 0, 0.49058462091883237, 0.871393556160433]
