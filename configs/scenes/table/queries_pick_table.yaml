# Goal query on the table (the original's queries format): pick Can1 from the front, the
# query frame 0.2 m in front of the can's centre (-x) and 2.5 cm above it, its x axis
# pointing at the can. Tight tolerances, as the original's: a 0.1 mm cube (full side
# lengths, world axes) and 0.003 rad. No start queries: the robot starts from its default
# state.
goal_queries:
  - objects: ["Can1"]
    tag: "Front"
    offset:
      position: [-0.2, 0.0, 0.025]
      orientation: [0, 0, 0, 1]
      position_tol: [0.0001, 0.0001, 0.0001]
      orientation_tol: [0.003, 0.003, 0.003]
    attached: "False"
