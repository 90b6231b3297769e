name: ""
robot_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.00076699, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
robot_model_name: baxter
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [head, l_gripper_l_finger, l_gripper_l_finger_2, l_gripper_l_finger_tip, l_gripper_r_finger, l_gripper_r_finger_2, l_gripper_r_finger_tip, left_gripper_base, left_hand, left_lower_elbow, left_lower_forearm, left_lower_shoulder, left_upper_elbow, left_upper_elbow_visual, left_upper_forearm, left_upper_forearm_visual, left_upper_shoulder, left_wrist, pedestal, pedestal_2, r_gripper_l_finger, r_gripper_l_finger_2, r_gripper_l_finger_tip, r_gripper_r_finger, r_gripper_r_finger_2, r_gripper_r_finger_tip, right_gripper_base, right_hand, right_lower_elbow, right_lower_forearm, right_lower_shoulder, right_upper_elbow, right_upper_elbow_visual, right_upper_forearm, right_upper_forearm_visual, right_upper_shoulder, right_wrist, torso, torso_collision_2, torso_collision_3, torso_collision_4, torso_collision_5]
  entry_values:
    - [false, true, true, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, true, false, true, true, true, false, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, false, true, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, false, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, false, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, false, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, false, true, true, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, true, false, true, true, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, true, true, true, false, true, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, true, true, false, true, true, false, false, true, true, true, true, true, false, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, true, true, true, true, false, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, false, true, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, false, true, true, true, true, true]
    - [false, true, true, false, true, true, false, true, true, true, true, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, false, true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, false, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, true, true, false, true, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, true, true, true, false, true, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, true, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, false, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, false, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, false, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, false, true, true, true, true, true, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, false, false, false, false, false, false, false, false, true, true, false, true, true, true, true, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, false, false, false, false, false, false, false, false, true, true, true, false, true, true, true, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, true, true, false, true, true, true, true, true, true, false, true, true, true, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, true, true, false, true, true, false, true, true, true, true, true, true, true, false, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, false, true, true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, true, true, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, true, false, false, false, true, true, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, false, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, false, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, true, false, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, true, true, false]
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07, 0.07, 0.07]
      primitive_poses:
        - position: [1.1823476597456402, -0.18889106765499256, 0.11728720728840902]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [1.1823476597456402, -0.18889106765499256, 0.03728720728840901]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [1.1348598625313422, -0.535654544849079, 0.39728720728840905]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [1.2298354569599381, 0.1578724095390939, 0.39728720728840905]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.8355841825515535, -0.14140327044069462, 0.49728720728840903]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.8355841825515535, -0.14140327044069462, 0.19728720728840898]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [1.2318852993447953, -0.19567503868560654, 0.7472872072884089]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.5291111369397266, -0.23637886486929044, 0.39728720728840905]
          orientation: [0, 0, -0.06799708823507015, 0.9976855195859826]
