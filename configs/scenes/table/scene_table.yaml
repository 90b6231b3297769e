# Table: a 1.2 x 2 m table on four legs with clutter on it: the can to pick (Can1) near the
# front edge, a large cube to its left, a tall cylinder at the back and four upright plates
# around the can. The original's scene format (world.collision_objects, one primitive per
# object); frame base_link (the robot's base before base_offset); metres, quaternions
# [x, y, z, w]. The top spans x 0.45..1.65, y -1..1, its top face at z 0.72; the clutter
# stands on it (the original's heights kept: the can 2 cm above the top face, the plates'
# feet 2 cm into it).
world:
  collision_objects:
    - id: Can1  # 0.12 m tall, 3 cm radius
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.12, 0.03]}  # height, radius
      primitive_poses:
        - {position: [0.85, 0, 0.8], orientation: [0, 0, 0, 1]}
    - id: Cube  # a 0.25 m cube, front left of the can
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.25, 0.25, 0.25]}
      primitive_poses:
        - {position: [0.75, 0.4, 0.85], orientation: [0, 0, 0, 1]}
    # Legs, 5 cm square and 0.7 m tall, 0.85 m either side of the middle; front ones at x 0.6.
    - id: table_leg_left_back
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.05, 0.05, 0.7]}
      primitive_poses:
        - {position: [1.5, 0.85, 0.35], orientation: [0, 0, 0, 1]}
    - id: table_leg_left_front
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.05, 0.05, 0.7]}
      primitive_poses:
        - {position: [0.6, 0.85, 0.35], orientation: [0, 0, 0, 1]}
    - id: table_leg_right_back
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.05, 0.05, 0.7]}
      primitive_poses:
        - {position: [1.5, -0.85, 0.35], orientation: [0, 0, 0, 1]}
    - id: table_leg_right_front
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.05, 0.05, 0.7]}
      primitive_poses:
        - {position: [0.6, -0.85, 0.35], orientation: [0, 0, 0, 1]}
    - id: table_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 2.0, 0.04]}
      primitive_poses:
        - {position: [1.05, 0, 0.7], orientation: [0, 0, 0, 1]}
    - id: Object1  # a tall cylinder behind the can, 0.35 m tall, 5 cm radius
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.35, 0.05]}
      primitive_poses:
        - {position: [1.35, 0, 0.85], orientation: [0, 0, 0, 1]}
    # Upright plates 0.2 m wide around the can: Object2 (2 cm thick, 0.4 m tall, facing y)
    # back right, Object3 (2 cm, 0.4 m, facing x) front left, Object4 and Object5 (5 cm
    # thick, 0.35 m tall, facing y) front right and back left.
    - id: Object2
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.2, 0.02, 0.4]}
      primitive_poses:
        - {position: [1.05, -0.2, 0.9], orientation: [0, 0, 0, 1]}
    - id: Object3
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.02, 0.2, 0.4]}
      primitive_poses:
        - {position: [0.65, 0.2, 0.9], orientation: [0, 0, 0, 1]}
    - id: Object4
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.2, 0.05, 0.35]}
      primitive_poses:
        - {position: [0.65, -0.2, 0.9], orientation: [0, 0, 0, 1]}
    - id: Object5
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.2, 0.05, 0.35]}
      primitive_poses:
        - {position: [1.05, 0.2, 0.9], orientation: [0, 0, 0, 1]}
