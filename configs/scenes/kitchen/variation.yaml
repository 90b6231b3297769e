# Variation of the kitchen (the original's variation format; mbm samples the type as written):
# the whole scene ("World", about the robot's base) moves up to 0.1 m in x and y, without
# turning. The doors' joints are drawn besides (kitchen.urdf), uniformly within their limits
# until no links collide.
- names: ["World"]
  position: [0.1, 0.1, 0]
  orientation: [0, 0, 0]
  type: "uniform"
