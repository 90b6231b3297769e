# The built-in Panda's queries at the table with bars: single_arm_queries.yaml with the goal 3 cm
# lower (z 0.22 in the table's frame). Within the Panda's soft joint limits (its URDF's safety
# controllers, which MoveIt and mbm bound its joints by) the built-in Panda's primitives, about
# 1 cm fuller than the meshes, reach the original's z 0.25 below the middle board only through
# a collision with it; at 0.22 they do in 61 scene samples for 20 problems.
#
# Queries at the table with bars for one arm (the original's queries format): start with the
# hand above the middle board (z 0.7, between it and the top board) and end below it (z 0.25,
# behind the bars), both at x 0.55 (the middle board starts at x 0.241), y 0. Offsets are from
# the shelves' object pose, its first collision shape in table_bars.urdf: the top board's centre
# (0.59, 0, 0.88) in the table's frame; the comments give each target in the table's frame,
# where the original writes it. The query frames keep the table's axes. Tolerances: a 1 cm cube
# (full side lengths, world axes) and 0.01 rad.
start_queries:
  - objects: ["shelves"]
    tag: "ArmAboveShelf"
    offset:
      position: [-0.04, 0, -0.18]  # the original's [0.55, 0, 0.7] in the table's frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
goal_queries:
  - objects: ["shelves"]
    tag: "ArmBelowShelf"
    offset:
      position: [-0.04, 0, -0.66]  # [0.55, 0, 0.22] in the table's frame (the original's z: 0.25)
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
