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
        - type: cylinder
          dimensions: [0.12, 0.033]
      primitive_poses:
        - position: [0.7006679649651972, 0.2552242347123236, 0.08]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: base
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.6328341632642177, 0.09868166723927373, 0.01]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.6951554017747362, -0.20498931133871792, 0.195]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.5705129247536992, 0.4023526458172654, 0.195]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.2]
      primitive_poses:
        - position: [0.3977340508167403, 0.050432966456936845, 0.12]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.35]
      primitive_poses:
        - position: [0.8679342757116951, 0.1469303680216106, 0.195]
          orientation: [0, 0, 0.10103513778758055, 0.9948828578944581]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.7552821384972789, 0.12381119889674087, 0.5865]
          orientation: [-0.05051756905935758, 0.49744143057755363, 0.08749899590331553, 0.8615938277849962]
