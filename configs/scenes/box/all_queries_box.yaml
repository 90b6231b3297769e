# Both goal queries of the original's box (scene_box.yaml; the original's queries format): the
# easy one (easy_queries_box.yaml, 0.5 m above the can) and the hard one (hard_queries_box.yaml,
# 0.25 m above it), the query frame's x axis pointing down. Tolerances: a 1 cm cube (full side
# lengths, world axes) and 0.01 rad. No start queries: the robot starts from its default state.
goal_queries:
  - objects: ["Can1"]
    tag: "FrontEasy"
    offset:
      position: [0, 0.0, 0.5]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
  - objects: ["Can1"]
    tag: "FrontHard"
    offset:
      position: [0, 0.0, 0.25]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
