# The hard queries in the kitchen (the original's): start at a point 15 cm inside the wall
# cupboard's open front (x 0.6; the front at 0.453) below its shelf, end at a point 5 cm inside
# the dishwasher's open front (x 0.4; the front at 0.348) above its rack; in the original's
# queries format. Offsets are from each link's object pose, its first collision shape in
# kitchen.urdf: the centre of the cupboard's bottom board (0.8135, -0.3, 1.346) and of the
# dishwasher's bottom (0.7625, -0.7285, 0.0405) in the kitchen frame; the comments give each
# target in the kitchen frame, where the original writes it. The query frames keep the kitchen's
# axes (x into the units). Tolerances: a 0.1 m cube (full side lengths, world axes) and 0.01
# rad.
start_queries:
  - objects: ["cupboard"]
    tag: "FrontHard"
    offset:
      position: [-0.2135, 0.3, 0.154]  # the original's [0.6, 0, 1.5] in the kitchen frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.1, 0.1, 0.1]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
goal_queries:
  - objects: ["kitchen_counter"]
    tag: "FrontHard"
    offset:
      position: [-0.3625, 0.2285, 0.5595]  # the original's [0.4, -0.5, 0.6] in the kitchen frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.1, 0.1, 0.1]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
