# The hard goal query in mbm's built-in box (the original's queries format), mirroring the
# original's FrontHard box query (same offset): a grasp of the can from above, the query frame
# 0.25 m above the can's centre: panda_link8 0.17 m above the can's centre, down in the box
# between its walls, the open fingers reaching to the can's top. The query frame is turned 90
# degrees about y: its x axis, the approach direction with box_panda.yaml's ee_offset, points
# down. Tolerances: a 1 cm cube (full side lengths, world axes) and 0.01 rad. No start queries:
# the robot starts from its default state.
goal_queries:
  - objects: ["can"]
    tag: "FrontHard"
    offset:
      position: [0, 0.0, 0.25]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
