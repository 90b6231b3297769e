# Variation of the table with bars (the original's variation format; mbm samples the type as
# written): each pair of bars moves up to 0.1 m sideways (y), on top of its joint drawn within
# its limits (table_bars.urdf). The table itself stays where base_offset puts it.
- names: ["right_bars", "left_bars"]
  position: [0, 0.1, 0]
  orientation: [0, 0, 0]
  type: "uniform"
