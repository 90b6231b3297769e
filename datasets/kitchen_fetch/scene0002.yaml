name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
robot_model_name: fetch
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]
  entry_values:
    - [false, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, false, true, true, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, true, false, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [false, true, false, false, true, true, true, false, false, true, true, false, true, true, true, true, false, false, true, true, true]
    - [true, true, true, true, false, true, false, true, true, false, true, true, true, true, true, true, true, true, true, false, true]
    - [false, false, false, true, true, false, true, false, false, true, true, false, true, false, true, true, false, false, true, true, true]
    - [false, false, false, true, false, true, false, false, false, true, false, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, false, true, false, false, false, true, false, true, true, false, true, true, true, true, true, false, false, false]
    - [true, true, true, false, true, false, false, true, false, false, true, true, false, true, true, true, true, true, false, false, false]
    - [false, false, false, true, false, true, true, false, false, false, true, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, false, true, true, true, true, true, true, true, true, true, true]
    - [true, true, true, false, true, false, false, true, true, false, true, false, true, true, true, true, true, true, true, false, false]
    - [false, false, false, true, true, true, true, false, false, true, true, true, false, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, false, false, true, true, false, true, true, false, false, true, true, true, true, true, false, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, false, true, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, true, false, true, true, false, true, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, false, true, false, false, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, false, false, false, false]
    - [true, true, true, true, true, true, true, false, false, true, true, true, true, true, true, false, false, false, false, true, true]
    - [false, false, false, true, false, true, true, false, false, true, true, false, true, false, true, true, false, false, true, false, true]
    - [false, false, false, true, true, true, true, false, false, true, true, false, true, true, true, false, false, false, true, true, false]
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
        - position: [0.8004219998067538, -0.3677922163266013, 1.346]
          orientation: [0, 0, 0, 1]
        - position: [1.0964219998067537, -0.3677922163266013, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.7359219998067538, -1.1567922163266013, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.7359219998067538, 0.42070778367339867, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.7359219998067538, -0.3682922163266013, 2.0215]
          orientation: [0, 0, 0, 1]
        - position: [0.7569219998067538, -0.3682922163266013, 1.675]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.3763011655133557, 0.8982825490436498, 1.6839]
          orientation: [-0, -0, -0.9974603453513234, 0.07122400895497587]
        - position: [0.3504387753288757, 1.2508852670903856, 1.6848999999999998]
          orientation: [0.7053122695373418, 0.05036307221204694, -0.705309678785472, 0.05036288721849282]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.17120020323322724, -0.8867341625034764, 1.6839]
          orientation: [0, 0, 0.33216541236960906, 0.9432211505396428]
        - position: [-0.0639506562049478, -0.651722836594516, 1.6848999999999998]
          orientation: [-0.23487684693640457, 0.6669592966409306, 0.23487598418715613, 0.6669568467671375]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [-0.09030469146687262, -0.7963022163266014, 0.06495703636201305]
          orientation: [0, -0.6751338541605864, 0, 0.7376952480301551]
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
        - position: [0.7494219998067537, -0.7962922163266014, 0.0405]
          orientation: [0, 0, 0, 1]
        - position: [1.0434219998067538, -0.7962922163266014, 0.4785]
          orientation: [0, 0, 0, 1]
        - position: [0.6289219998067538, -0.7962922163266014, 0.813]
          orientation: [0, 0, 0, 1]
        - position: [0.6289219998067538, -1.1772922163266013, 0.4105]
          orientation: [0, 0, 0, 1]
        - position: [0.6289219998067538, -0.4152922163266013, 0.4105]
          orientation: [0, 0, 0, 1]
        - position: [0.6334219998067537, -0.7962922163266014, 0.463]
          orientation: [0, 0, 0, 1]
        - position: [0.7519219998067538, 0.4312077836733987, 0.3435]
          orientation: [0, 0, 0, 1]
        - position: [0.4494219998067538, 0.4312077836733987, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [1.0544219998067537, 0.4312077836733987, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [0.7519219998067538, -0.27879221632660134, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [0.7519219998067538, 0.8157077836733986, 0.78]
          orientation: [0, 0, 0, 1]
