# Queries on the table for the KUKA + ShadowHand (table_under_pick_shadowhand.yaml), the
# original's queries_under_pick_table_shadow.yaml in its queries format: start with the hand
# under the table (the query frame 0.5 m in front of the top's centre and 0.3 m below it, as in
# queries_under_pick_table.yaml), then reach Can1: the query frame 5 cm beside the can's centre
# (-y) and 8 cm above it, turned half a turn about the (x + z) diagonal (its x axis up, its y
# axis to -y, its z axis forward). With ee_dependency every fingertip takes each query through
# its own ee_offset (the problem config's). Tolerances as the original's: a 0.1 mm cube (full
# side lengths, world axes) and 0.003 rad.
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
      position: [0, -0.05, 0.08]
      orientation: [0.707, 0, 0.707, 0]
      position_tol: [0.0001, 0.0001, 0.0001]
      orientation_tol: [0.003, 0.003, 0.003]
    attached: "False"
