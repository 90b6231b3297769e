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
        - position: [0.8899999999999999, 0, 1.08]
          orientation: [0, 0, 0, 1]
        - position: [1.0295, 0, 0.7084999999999999]
          orientation: [0, 0, 0, 1]
        - position: [1.0355, 0.9735, 0.6145]
          orientation: [0, 0, 0, 1]
        - position: [1.0355, -0.9685, 0.6145]
          orientation: [0, 0, 0, 1]
    - id: left_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.3172, 0.34260231204897484, 0.6455]
          orientation: [0, 0, 0, 1]
        - position: [0.4454, 0.42770231204897485, 0.6455]
          orientation: [0, 0, 0, 1]
    - id: right_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.3172, -0.4693502589363213, 0.6455]
          orientation: [0, 0, 0, 1]
        - position: [0.4402, -0.5544502589363213, 0.6455]
          orientation: [0, 0, 0, 1]
