name: box
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
world:
  collision_objects:
    - id: can
      primitives:
        - type: pyramid
          dimensions: [0.12, 0.033]
      primitive_poses:
        - position: [0.6366492688748175, -0.0514990293459384, 0.08]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: base
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.5807976410721515, -0.07366573903643091, 0.01]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.5303636327828477, -0.3795356636904812, 0.195]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.6312316493614553, 0.23220418561761944, 0.195]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.2]
      primitive_poses:
        - position: [0.3439951187593383, -0.03462005519955061, 0.12]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.35]
      primitive_poses:
        - position: [0.8176001633849647, -0.1127114228733112, 0.195]
          orientation: [0, 0, -0.08161747269001823, 0.9966637287228297]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.704132288110075, -0.09400203270147274, 0.5865]
          orientation: [0.04080873647875651, 0.4983318659946578, -0.07068280466501937, 0.8631361071615395]
