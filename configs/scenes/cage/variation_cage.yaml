# Variation of the cage (the original's variation format; mbm samples the type as written):
# the whole scene ("World", about the robot's base) moves up to 0.1 m along each axis and
# turns up to 0.5 rad about the vertical. The cube stays where it is in the cage.
- names: ["World"]
  position: [0.1, 0.1, 0.1]
  orientation: [0, 0, 0.5]
  type: "uniform"
