# Thin bookshelf: a narrow (0.62 m deep) five-compartment shelf on four corner legs, split
# down the middle by a vertical board, with ten cans: each compartment holds a pair of cans,
# one behind the other (x = 0.8 front, 1.1 back), on alternating sides (y = +0.25 in the
# odd compartments counted from the bottom, -0.25 in the even ones). The original's scene
# format; frame base_link (the robot's base before base_offset); metres, quaternions [x, y, z, w].
# Boards x 0.69..1.31, y -0.5..0.5, 4 cm thick, 0.25 m apart (centres z = 0.35 .. 1.6); the
# divider (y = 0) runs from z 0.2 to 1.6; the legs stand at the board corners, 1.64 m tall.
world:
  collision_objects:
    # Cans 0.14 m tall, 3 cm radius, standing on their boards (centre 9 cm above the board's).
    - id: Can1
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}  # height, radius
      primitive_poses:
        - {position: [1.1, 0.25, 0.44], orientation: [0, 0, 0, 1]}
    - id: Can2
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, 0.25, 0.44], orientation: [0, 0, 0, 1]}
    - id: Can3
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [1.1, -0.25, 0.69], orientation: [0, 0, 0, 1]}
    - id: Can4
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, -0.25, 0.69], orientation: [0, 0, 0, 1]}
    - id: Can5
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [1.1, 0.25, 0.94], orientation: [0, 0, 0, 1]}
    - id: Can6
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, 0.25, 0.94], orientation: [0, 0, 0, 1]}
    - id: Can7
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [1.1, -0.25, 1.19], orientation: [0, 0, 0, 1]}
    - id: Can8
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, -0.25, 1.19], orientation: [0, 0, 0, 1]}
    - id: Can9
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [1.1, 0.25, 1.44], orientation: [0, 0, 0, 1]}
    - id: Can10
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, 0.25, 1.44], orientation: [0, 0, 0, 1]}
    # The five boards the cans stand on, bottom to top.
    - id: shelf_bottom
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 0.35], orientation: [0, 0, 0, 1]}
    - id: shelf_middle_bottom
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 0.6], orientation: [0, 0, 0, 1]}
    - id: shelf_middle
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 0.85], orientation: [0, 0, 0, 1]}
    - id: shelf_middle_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 1.1], orientation: [0, 0, 0, 1]}
    - id: shelf_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 1.35], orientation: [0, 0, 0, 1]}
    # The vertical divider between the two halves.
    - id: shelf_vert
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 0.04, 1.4]}
      primitive_poses:
        - {position: [1, 0, 0.9], orientation: [0, 0, 0, 1]}
    # The roof board, above the top compartment.
    - id: shelf_top_top
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.62, 1, 0.04]}
      primitive_poses:
        - {position: [1, 0, 1.6], orientation: [0, 0, 0, 1]}
    # Corner legs: front (x 0.7) and back (x 1.3), right (y +0.5) and left (y -0.5).
    - id: leg_fr
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.04, 1.64]}
      primitive_poses:
        - {position: [0.7, 0.5, 0.82], orientation: [0, 0, 0, 1]}
    - id: leg_fl
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.04, 1.64]}
      primitive_poses:
        - {position: [0.7, -0.5, 0.82], orientation: [0, 0, 0, 1]}
    - id: leg_br
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.04, 1.64]}
      primitive_poses:
        - {position: [1.3, 0.5, 0.82], orientation: [0, 0, 0, 1]}
    - id: leg_bl
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.04, 1.64]}
      primitive_poses:
        - {position: [1.3, -0.5, 0.82], orientation: [0, 0, 0, 1]}
