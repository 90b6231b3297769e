# The easy queries in the kitchen (the original's): start at a point 5 cm in front of the wall
# cupboard's open front (x 0.4) below the height of its shelf, end at a point 15 cm in front of
# the dishwasher (x 0.2) at the height of its upper half; in the original's queries format.
# Offsets are from each link's object pose, its first collision shape in kitchen.urdf: the
# centre of the cupboard's bottom board (0.8135, -0.3, 1.346) and of the dishwasher's bottom
# (0.7625, -0.7285, 0.0405) in the kitchen frame; the comments give each target in the kitchen
# frame, where the original writes it. The query frames keep the kitchen's axes (x into the
# units). Tolerances: a 0.1 m cube (full side lengths, world axes) and 0.01 rad.
start_queries:
  - objects: ["cupboard"]
    tag: "FrontEasy"
    offset:
      position: [-0.4135, 0.3, 0.154]  # the original's [0.4, 0, 1.5] in the kitchen frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.1, 0.1, 0.1]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
goal_queries:
  - objects: ["kitchen_counter"]
    tag: "FrontEasy"
    offset:
      position: [-0.5625, 0.2285, 0.5595]  # the original's [0.2, -0.5, 0.6] in the kitchen frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.1, 0.1, 0.1]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
