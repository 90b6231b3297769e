# Variation of the original's box (scene_box.yaml; the original's variation format, mbm samples
# the type as written): the whole scene ("World", about the robot's base) moves up to 0.1 m
# along each axis and turns up to 1.57 rad about the vertical; the can moves up to 0.2 m either
# way across the box (y).
- names: ["World"]
  position: [0.1, 0.1, 0.1]
  orientation: [0, 0, 1.57]
  type: "uniform"
- names: ["Can1"]
  position: [0, 0.2, 0]
  orientation: [0, 0, 0]
  type: "uniform"
