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
        - position: [0.6822267361516117, 0.7617647310099519, 1.38]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8281382149480389, 0.2885103770321192, 1.38]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5099363743802036, 0.3500198490248815, 1.38]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8981866556002435, 0.5129299142482922, 0.7799999999999999]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6437563802183905, 0.5009600768480327, 0.7799999999999999]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3162120088813696, 0.5732342635988659, 0.7799999999999999]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7185079180902694, 0.7199605791902448, 1.08]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9276406932912074, 0.17386095028169524, 1.08]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.49488442735153276, 0.36736310646981857, 1.08]
          orientation: [0, 0, 0.34983307721403833, 0.9368120505666849]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.873893139712041, 0.693487170942537, 0.6999999999999998]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.873893139712041, 0.693487170942537, 1]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.873893139712041, 0.693487170942537, 1.2999999999999998]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.873893139712041, 0.693487170942537, 1.6]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.2016209821329773, 0.31587035285558, 0.82]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.5461652972911044, 1.071103989029494, 0.82]
          orientation: [0, 0, 0.34983307721403817, 0.9368120505666848]
