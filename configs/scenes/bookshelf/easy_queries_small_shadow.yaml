# Goal queries on the small bookshelf for the KUKA + ShadowHand (bookshelf_small_shadowhand.yaml), the
# original's easy_queries_small_shadow.yaml in its queries format: the front can (nearest the robot). The
# query frame stands 8 cm beside the can's centre (-y) and 5 cm above it, turned half a turn
# about the (x + z) diagonal: its x axis points up, its y axis to -y, its z axis forward (+x).
# With ee_dependency every fingertip takes this one query through its own ee_offset (the
# problem config's: the fingers 2 cm apart along the query frame's x axis, the thumb across
# from them). Each tip must end within a 1 cm cube (full side lengths, world axes) and 0.01 rad.
# No start queries: the robot starts from its default state.
goal_queries:
  - objects: ["Can3"]
    tag: "Front"
    offset:
      position: [0, -0.08, 0.05]
      orientation: [0.707, 0, 0.707, 0]
      position_tol: [0.01, 0.01, 0.01]
      orientation_tol: [0.01, 0.01, 0.01]
    attached: "False"
