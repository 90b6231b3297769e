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
    - id: cupboard
      primitives:
        - type: box
          dimensions: [0.721, 1.694, 0.05]
        - type: box
          dimensions: [0.129, 1.694, 0.676]
        - type: box
          dimensions: [0.592, 0.116, 0.676]
        - type: box
          dimensions: [0.592, 0.117, 0.676]
        - type: box
          dimensions: [0.592, 1.461, 0.051]
        - type: box
          dimensions: [0.55, 1.461, 0.062]
      primitive_poses:
        - position: [0.8616908560642735, -0.30012263961366065, 1.4460000000000002]
          orientation: [0, 0, 0, 1]
        - position: [1.1576908560642734, -0.30012263961366065, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7971908560642735, -1.0891226396136606, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7971908560642735, 0.48837736038633933, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7971908560642735, -0.30062263961366065, 2.1215]
          orientation: [0, 0, 0, 1]
        - position: [0.8181908560642734, -0.30062263961366065, 1.7750000000000001]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.15963966465091112, 0.8045578142170071, 1.7839]
          orientation: [-0, -0, -0.8951929567943536, 0.4456787745740003]
        - position: [-0.1070255641781942, 1.036693971963966, 1.7849]
          orientation: [0.6329981727825802, 0.31514306252314456, -0.6329958476547317, 0.315141904940165]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.09256090265056521, -1.0214129925641637, 1.7839]
          orientation: [0, 0, 0.5926629970926279, 0.8054505396839607]
        - position: [-0.2336845816223717, -0.9574588371751912, 1.7849]
          orientation: [-0.419076793877929, 0.5695405845377025, 0.4190752545257381, 0.5695384925021627]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [0.15400202956841338, -0.7286326396136606, 0.47583682972174257]
          orientation: [0, -0.28739132919806715, 0, 0.9578132510577249]
    - id: kitchen_counter
      primitives:
        - type: box
          dimensions: [0.829, 0.829, 0.071]
        - type: box
          dimensions: [0.241, 0.829, 0.805]
        - type: box
          dimensions: [0.588, 0.829, 0.136]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.579, 0.695, 0.056]
        - type: box
          dimensions: [0.818, 1.638, 0.677]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.392, 0.218, 0.196]
        - type: box
          dimensions: [0.392, 0.869, 0.196]
      primitive_poses:
        - position: [0.8106908560642734, -0.7286226396136607, 0.1405]
          orientation: [0, 0, 0, 1]
        - position: [1.1046908560642734, -0.7286226396136607, 0.5785]
          orientation: [0, 0, 0, 1]
        - position: [0.6901908560642736, -0.7286226396136607, 0.9129999999999999]
          orientation: [0, 0, 0, 1]
        - position: [0.6901908560642736, -1.1096226396136606, 0.5105]
          orientation: [0, 0, 0, 1]
        - position: [0.6901908560642736, -0.34762263961366063, 0.5105]
          orientation: [0, 0, 0, 1]
        - position: [0.6946908560642735, -0.7286226396136607, 0.5630000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.8131908560642735, 0.49887736038633934, 0.4435]
          orientation: [0, 0, 0, 1]
        - position: [0.5106908560642736, 0.49887736038633934, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [1.1156908560642733, 0.49887736038633934, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [0.8131908560642735, -0.21112263961366065, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [0.8131908560642735, 0.8833773603863393, 0.88]
          orientation: [0, 0, 0, 1]
