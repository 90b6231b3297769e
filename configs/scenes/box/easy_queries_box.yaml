# The easy goal query in the original's box (scene_box.yaml; the original's queries format): the
# query frame 0.5 m above the can's centre (z 1.05, 5 cm above the front wall, under the lid),
# turned 90 degrees about y so that its x axis points down at the can. Tolerances: a 1 cm cube
# (full side lengths, world axes) and 0.01 rad. No start queries: the robot starts from its
# default state.
goal_queries:
  - objects: ["Can1"]
    tag: "FrontEasy"
    offset:
      position: [0, 0.0, 0.5]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
