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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.06714700131897083, -1.0550488790353896, 0.27203885371423886]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.24433405194064406, -0.885128488044239, 0.27203885371423886]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.04948165004688458, -0.6646980059673094, 0.27203885371423886]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.06716528666762464, -1.1555433919084532, 0.1920388537142388]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [-0.4303652852326044, -1.2051753375143939, 0.3420388537142387]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [0.5646958585678536, -1.1059114463025126, 0.3420388537142387]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.06716528666762464, -1.1555433919084532, 0.49203885371423883]
          orientation: [0, 0, -0.6710946687271918, 0.7413716649602551]
