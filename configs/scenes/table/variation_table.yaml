# Variation of the table (the original's variation format; mbm samples the type as written):
# the whole scene ("World", about the robot's base) moves up to 0.1 m along each axis and
# turns up to 1.57 rad about the vertical; the can slides up to 5 cm in x and y; the clutter
# objects each move up to 0.1 m in x and y and turn up to 1.57 rad about their vertical.
- names: ["World"]
  position: [0.1, 0.1, 0.1]
  orientation: [0, 0, 1.57]
  type: "uniform"
- names: ["Can1"]
  position: [0.05, 0.05, 0]
  orientation: [0, 0, 0]
  type: "uniform"
- names: ["Object1", "Object2", "Object3", "Object4", "Object5", "Cube"]
  position: [0.1, 0.1, 0]
  orientation: [0, 0, 1.57]
  type: "uniform"
