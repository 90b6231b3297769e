# Tall bookshelf: four boards make three compartments, each holding three cans in a row along
# x (front to back: Can3 Can2 Can1 in the top compartment, Can9 Can8 Can7 in the middle one,
# Can6 Can5 Can4 in the bottom one). The original's scene format; frame base_link (the robot's
# base before base_offset); metres, quaternions [x, y, z, w].
# Boards 1.2 m deep (x 0.4..1.6), 1 m wide, 4 cm thick, 0.3 m apart (z = 0.7, 1.0, 1.3, 1.6);
# the side walls run from the floor to the top board's top face (1.64 m) and are 1.3 m deep.
world:
  collision_objects:
    # Cans 0.14 m tall, 3 cm radius, each 6 cm above its board's centre plane.
    - id: Can1
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}  # height, radius
      primitive_poses:
        - {position: [0.9, 0, 1.38], orientation: [0, 0, 0, 1]}
    - id: Can2
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.7, 0, 1.38], orientation: [0, 0, 0, 1]}
    - id: Can3
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.5, 0, 1.38], orientation: [0, 0, 0, 1]}
    - id: Can4
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.9, 0, 0.78], orientation: [0, 0, 0, 1]}
    - id: Can5
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.7, 0, 0.78], orientation: [0, 0, 0, 1]}
    - id: Can6
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.5, 0, 0.78], orientation: [0, 0, 0, 1]}
    - id: Can7
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.9, 0, 1.08], orientation: [0, 0, 0, 1]}
    - id: Can8
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.7, 0, 1.08], orientation: [0, 0, 0, 1]}
    - id: Can9
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.5, 0, 1.08], orientation: [0, 0, 0, 1]}
    - id: shelf_bottom
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 1.0, 0.04]}
      primitive_poses:
        - {position: [1.0, 0, 0.7], orientation: [0, 0, 0, 1]}
    - id: shelf_middle_bottom
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 1.0, 0.04]}
      primitive_poses:
        - {position: [1.0, 0, 1.0], orientation: [0, 0, 0, 1]}
    - id: shelf_middle_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 1.0, 0.04]}
      primitive_poses:
        - {position: [1.0, 0, 1.3], orientation: [0, 0, 0, 1]}
    - id: shelf_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 1.0, 0.04]}
      primitive_poses:
        - {position: [1.0, 0, 1.6], orientation: [0, 0, 0, 1]}
    - id: side_left
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.3, 0.04, 1.64]}
      primitive_poses:
        - {position: [1.0, -0.5, 0.82], orientation: [0, 0, 0, 1]}
    - id: side_right
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.3, 0.04, 1.64]}
      primitive_poses:
        - {position: [1.0, 0.5, 0.82], orientation: [0, 0, 0, 1]}
