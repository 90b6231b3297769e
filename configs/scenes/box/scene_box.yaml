# The original MotionBenchMaker's box (its configs/scenes/box/scene_box.yaml), for the robots
# other than the Panda: a 0.7 m box on a stand, walls all round, its lid hinged at the back and
# tilted 45 degrees open towards the front, and a can inside. It is the cage with a solid front
# wall and a tilted lid. The original's scene format (world.collision_objects, one primitive per
# object); frame base_link (the robot's base before base_offset); metres, quaternions
# [x, y, z, w]. All primitives, the original's numbers.
# Inside: x 0.47..1.13 (front wall at x 0.45, back wall at 1.15), y -0.33..0.33, z 0.46 (the
# floor's top face) up; the front wall ends at z 1.0, the side and back walls at 1.15. The lid
# runs from (x 0.65, z 1.60) down to (1.15, 1.10), over the back wall's top edge, so the box
# opens above its front wall, under the lid.
# mbm's own box (assets/scenes/box.yaml, used by box_panda.yaml) is a different, smaller box:
# see docs/ENVIRONMENTS.md.
world:
  collision_objects:
    - id: Can1  # 0.14 m tall, 3 cm radius; its foot 2 cm above the floor, as in the original
      header: {frame_id: base_link}
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0.8, 0, 0.55], orientation: [0, 0, 0, 1]}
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
    - id: side_front  # 0.6 m tall: z 0.4..1.0
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.7, 0.6]}
      primitive_poses:
        - {position: [0.45, 0, 0.7], orientation: [0, 0, 0, 1]}
    - id: side_cap  # the lid, turned 45 degrees about y
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.7, 0.7, 0.04]}
      primitive_poses:
        - {position: [0.9, 0, 1.35], orientation: [0, 0.383, 0, 0.924]}
    - id: side_back
      header: {frame_id: base_link}
      primitives:
        - {type: box, dimensions: [0.04, 0.7, 0.7]}
      primitive_poses:
        - {position: [1.15, 0, 0.8], orientation: [0, 0, 0, 1]}
