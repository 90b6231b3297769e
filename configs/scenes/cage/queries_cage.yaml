# Goal query in the cage (the original's queries format): the query frame 0.21 m above the
# cube's centre, turned 90 degrees about y (its x axis pointing down). With the Panda's
# ee_offset of cage_panda.yaml this puts the hand level with the cube, reaching in
# horizontally between the bars. Tolerances: a 5 x 5 x 1 cm box (full side lengths, world
# axes) and 0.01 rad. No start queries: the robot starts from its default state.
goal_queries:
  - objects: ["Cube1"]
    tag: "Front"
    offset:
      position: [0, 0.0, 0.21]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.05, 0.05, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
