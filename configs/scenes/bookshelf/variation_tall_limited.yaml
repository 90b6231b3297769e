# A limited variation of the tall bookshelf (the original's variation format; mbm samples the
# type as written), for bookshelf_tall_both_arms_easy_baxter.yaml: the shelf stays where it is
# ("World" does not move); only the cans slide, each on its own along its board (y), up to
# 0.45 m either way.
- names: ["World"]
  position: [0, 0, 0]
  orientation: [0, 0, 0]
  type: "uniform"
- names: ["Can1", "Can2", "Can3", "Can4", "Can5", "Can6", "Can7", "Can8", "Can9"]
  position: [0, 0.45, 0]
  orientation: [0, 0, 0]
  type: "uniform"
