# Cage: a 0.7 m box frame (floor, two side walls, back wall and roof) whose front is closed
# by two horizontal bars only, with a small cube on the floor; the arm reaches in between
# the bars. The original's scene format (world.collision_objects, one primitive per object);
# frame base_link (the robot's base before base_offset); metres, quaternions [x, y, z, w].
# Inside: x 0.47..1.13 (front bars at x 0.45, back wall at 1.15), y -0.33..0.33, z 0.46 (the
# floor's top face) .. 1.13 (the roof's bottom face).
world:
  collision_objects:
    - id: Cube1  # 7 cm cube standing on the floor
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.07, 0.07, 0.07]}
      primitive_poses:
        - {position: [0.8, 0, 0.52], orientation: [0, 0, 0, 1]}
    - id: base  # the floor plate
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.7, 0.7, 0.04]}
      primitive_poses:
        - {position: [0.8, 0, 0.44], orientation: [0, 0, 0, 1]}
    - id: side_left
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.7, 0.04, 0.7]}
      primitive_poses:
        - {position: [0.8, -0.35, 0.8], orientation: [0, 0, 0, 1]}
    - id: side_right
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.7, 0.04, 0.7]}
      primitive_poses:
        - {position: [0.8, 0.35, 0.8], orientation: [0, 0, 0, 1]}
    # The front bars, 4 cm square, across the whole width: the upper one (B) at z 0.9, the
    # lower one (A) at 0.6, leaving a 0.26 m slot between them.
    - id: side_frontB
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.7, 0.04]}
      primitive_poses:
        - {position: [0.45, 0, 0.9], orientation: [0, 0, 0, 1]}
    - id: side_frontA
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.7, 0.04]}
      primitive_poses:
        - {position: [0.45, 0, 0.6], orientation: [0, 0, 0, 1]}
    - id: side_cap  # the roof, 0.65 m square: x 0.525..1.175, past the back wall by 2.5 cm
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.65, 0.65, 0.04]}
      primitive_poses:
        - {position: [0.85, 0, 1.15], orientation: [0, 0, 0, 1]}
    - id: side_back
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.7, 0.7]}
      primitive_poses:
        - {position: [1.15, 0, 0.8], orientation: [0, 0, 0, 1]}
