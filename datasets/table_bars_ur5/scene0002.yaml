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
    - id: shelves
      primitives:
        - type: box
          dimensions: [1.302, 2, 0.058]
        - type: box
          dimensions: [0.977, 2, 0.059]
        - type: box
          dimensions: [1.005, 0.061, 0.977]
        - type: box
          dimensions: [1.005, 0.061, 0.977]
      primitive_poses:
        - position: [1.29, 0, 1.03]
          orientation: [0, 0, 0, 1]
        - position: [1.4295, 0, 0.6585]
          orientation: [0, 0, 0, 1]
        - position: [1.4355, 0.9735, 0.5645]
          orientation: [0, 0, 0, 1]
        - position: [1.4355, -0.9685, 0.5645]
          orientation: [0, 0, 0, 1]
    - id: left_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.7172, 0.7751931182663457, 0.5955]
          orientation: [0, 0, 0, 1]
        - position: [0.8453999999999999, 0.8602931182663457, 0.5955]
          orientation: [0, 0, 0, 1]
    - id: right_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.7172, -0.5293184109314626, 0.5955]
          orientation: [0, 0, 0, 1]
        - position: [0.8402, -0.6144184109314625, 0.5955]
          orientation: [0, 0, 0, 1]
