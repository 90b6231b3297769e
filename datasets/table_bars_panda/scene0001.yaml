name: ""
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
  []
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
        - position: [1.1400000000000001, 0, 0.28]
          orientation: [0, 0, 0, 1]
        - position: [1.2795, 0, -0.09150000000000003]
          orientation: [0, 0, 0, 1]
        - position: [1.2855, 0.9735, -0.1855]
          orientation: [0, 0, 0, 1]
        - position: [1.2855, -0.9685, -0.1855]
          orientation: [0, 0, 0, 1]
    - id: left_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.5672, 0.34260231204897484, -0.15449999999999997]
          orientation: [0, 0, 0, 1]
        - position: [0.6954, 0.42770231204897485, -0.15449999999999997]
          orientation: [0, 0, 0, 1]
    - id: right_bars
      primitives:
        - type: cylinder
          dimensions: [0.905, 0.036]
        - type: cylinder
          dimensions: [0.905, 0.036]
      primitive_poses:
        - position: [0.5672, -0.4693502589363213, -0.15449999999999997]
          orientation: [0, 0, 0, 1]
        - position: [0.6902, -0.5544502589363213, -0.15449999999999997]
          orientation: [0, 0, 0, 1]
