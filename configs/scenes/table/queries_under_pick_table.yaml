# Queries on the table (the original's queries format): start with the hand under the table
# (the query frame 0.5 m in front of the top's centre and 0.3 m below it, x axis forward),
# then pick Can1 from the front as in queries_pick_table.yaml (0.2 m in front of the can's
# centre, 2.5 cm above it). Tolerances as the original's: a 0.1 mm cube (full side lengths,
# world axes) and 0.003 rad.
start_queries:
  - objects: ["table_top"]
    tag: "Under"
    offset:
      position: [-0.5, 0.0, -0.3]
      orientation: [0, 0, 0, 1]
      position_tol: [0.0001, 0.0001, 0.0001]
      orientation_tol: [0.003, 0.003, 0.003]
    attached: "False"
goal_queries:
  - objects: ["Can1"]
    tag: "Front"
    offset:
      position: [-0.2, 0.0, 0.025]
      orientation: [0, 0, 0, 1]
      position_tol: [0.0001, 0.0001, 0.0001]
      orientation_tol: [0.003, 0.003, 0.003]
    attached: "False"
