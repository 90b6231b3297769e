# Variation of the small bookshelf (the original's variation format; mbm samples the type as
# written). The whole scene ("World", about the robot's base) moves up to 0.1 m in x and y
# and 0.4 m in height and turns up to 1.57 rad about the vertical; each can slides on its own
# along the board (its y axis), up to 0.45 m either way: as far as the side walls allow.
- names: ["World"]
  position: [0.1, 0.1, 0.4]
  orientation: [0, 0, 1.57]
  type: "uniform"
- names: ["Can1", "Can2", "Can3"]
  position: [0, 0.45, 0]
  orientation: [0, 0, 0]
  type: "uniform"
