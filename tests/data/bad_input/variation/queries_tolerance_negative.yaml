# Grasps of the can in mbm's built-in box (the original's queries format): offsets are poses
# of the grasp frame in the can's frame (z up, the can's centre at the origin); tolerances are
# the full side lengths of a box (m) and per-axis angles (rad). Without start queries the
# robot starts from its default state.
goal_queries:
  - objects: ["can"]
    tag: "Front"
    offset:
      position: [-0.02, 0.0, 0.02]
      orientation: [0, 0, 0, 1]
      position_tol: [-0.01, 0.01, 0.01]
      orientation_tol: [0.02, 0.02, 0.02]
    attached: "False"
  - objects: ["can"]
    tag: "FrontHigh"
    offset:
      position: [-0.12, 0.0, 0.1]
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.02, 0.02, 0.02]
    attached: "False"
