# Goal queries on the thin bookshelf, the front can of each row (nearest the robot), in the
# original's queries format: a side grasp from the front. The grasp frame stands 0.2 m in front
# of the can's centre (-x, towards the robot) and 5 cm above it, its x axis pointing at the can;
# the tip must end within a 1 cm cube (full side lengths, world axes) and 0.01 rad of it. No
# start queries: the robot starts from its default state.
goal_queries:
  - objects: ["Can2", "Can4", "Can6", "Can8", "Can10"]
    tag: "Front"
    offset:
      position: [-0.2, 0.0, 0.05]
      orientation: [0, 0, 0, 1]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
