# The hard goal query in the original's box (scene_box.yaml; the original's queries format): the
# query frame 0.25 m above the can's centre (z 0.8), down in the box below its front wall's top,
# turned 90 degrees about y so that its x axis points down at the can. Tolerances: a 1 cm cube
# (full side lengths, world axes) and 0.01 rad. No start queries: the robot starts from its
# default state.
goal_queries:
  - objects: ["Can1"]
    tag: "FrontHard"
    offset:
      position: [0, 0.0, 0.25]
      orientation: [0, 0.707, 0, 0.707]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
