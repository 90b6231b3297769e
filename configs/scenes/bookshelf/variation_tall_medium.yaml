# A medium variation of the tall bookshelf (the original's variation format; mbm samples the
# type as written), for bookshelf_tall_both_arms_medium_baxter.yaml: the whole scene ("World",
# about the robot's base) moves up to 0.1 m in x and y and turns up to 0.26 rad (15 degrees)
# about the vertical, against variation_tall.yaml's 1.57 rad; each can slides on its own along
# its board (y), up to 0.45 m either way.
- names: ["World"]
  position: [0.1, 0.1, 0]
  orientation: [0, 0, 0.26]
  type: "uniform"
- names: ["Can1", "Can2", "Can3", "Can4", "Can5", "Can6", "Can7", "Can8", "Can9"]
  position: [0, 0.45, 0]
  orientation: [0, 0, 0]
  type: "uniform"
