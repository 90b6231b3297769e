# Small bookshelf: one compartment, open at the front (-x) and at the back, holding three cans
# in a row along x. The original MotionBenchMaker's scene format (world.collision_objects;
# one primitive per object, its pose the object's pose). Frame: base_link, the robot's base
# before the problem config's base_offset moves the scene; metres, quaternions [x, y, z, w].
# Boards 1.2 m deep (x 0.4..1.6) and 1 m wide (y -0.5..0.5), 4 cm thick; the compartment is
# 0.26 m high between the bottom board (top face z = 1.02) and the top board (z = 1.28).
world:
  collision_objects:
    # Cans 0.14 m tall, 3 cm radius, on the bottom board; Can3 at the front, Can1 deepest in.
    - id: Can1
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}  # height, radius
      primitive_poses:
        - {position: [0.9, 0, 1.08], orientation: [0, 0, 0, 1]}
    - id: Can2
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.7, 0, 1.08], orientation: [0, 0, 0, 1]}
    - id: Can3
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
        - {position: [1.0, 0, 1.0], orientation: [0, 0, 0, 1]}
    # The side walls stand between the boards' edges (centred on y = -0.5 and 0.5).
    - id: side_left
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 0.04, 0.34]}
      primitive_poses:
        - {position: [1.0, -0.5, 1.15], orientation: [0, 0, 0, 1]}
    - id: side_right
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 0.04, 0.34]}
      primitive_poses:
        - {position: [1.0, 0.5, 1.15], orientation: [0, 0, 0, 1]}
    - id: shelf_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [1.2, 1.0, 0.04]}
      primitive_poses:
        - {position: [1.0, 0, 1.3], orientation: [0, 0, 0, 1]}
