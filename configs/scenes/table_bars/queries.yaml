# Queries at the table with bars for two arms (the original's queries format; Baxter's configs
# use them): each arm starts with its hand above the middle board (z 0.7) and ends below it (z
# 0.25), at x 0.35 and 0.2 m to its side of the middle (R: -y, L: +y). Offsets are from the
# shelves' object pose, its first collision shape in table_bars.urdf: the top board's centre
# (0.59, 0, 0.88) in the table's frame; the comments give each target in the table's frame,
# where the original writes it. The query frames keep the table's axes. Tolerances: a 1 cm cube
# (full side lengths, world axes) and 0.01 rad.
start_queries:
  - objects: ["shelves"]
    tag: "ArmAboveShelfR"
    offset:
      position: [-0.24, -0.2, -0.18]  # the original's [0.35, -0.2, 0.7] in the table's frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
  - objects: ["shelves"]
    tag: "ArmAboveShelfL"
    offset:
      position: [-0.24, 0.2, -0.18]  # the original's [0.35, 0.2, 0.7] in the table's frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
goal_queries:
  - objects: ["shelves"]
    tag: "ArmBelowShelfR"
    offset:
      position: [-0.24, -0.2, -0.63]  # the original's [0.35, -0.2, 0.25] in the table's frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
  - objects: ["shelves"]
    tag: "ArmBelowShelfL"
    offset:
      position: [-0.24, 0.2, -0.63]  # the original's [0.35, 0.2, 0.25] in the table's frame
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
