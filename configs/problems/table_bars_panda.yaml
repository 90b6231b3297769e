# mbm's table with bars for its built-in Panda (the original's problem config format): the
# Panda moves its hand from above the table's middle board to below it, past the sliding bars.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/panda_queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: panda_arm
samples: 100
# The table 0.55 m further away and 0.6 m lower: the bars 0.55 m in front of the Panda's
# base, the middle board's top face 6 cm below it. The original puts its Panda 5 cm further
# back (0.6 m); there its forearm (panda_link5) passes within millimetres of the top board
# at the goal, and the built-in Panda's primitives, about 1 cm fuller than the meshes,
# collide there in almost every draw (863 attempts for 10 problems; 10 from 0.55 m).
base_offset:
  position: [0.55, 0, -0.6]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame, the original's Panda offset for this
# table: panda_link8 ends 0.35 m short of the query point (towards the robot) and 0.41 m
# above it, the hand pointing along the query's x axis, into the table.
ee_offset:
  position: [0.29, -0.29, 0.35]
  orientation: [-0.271, -0.653, -0.271, 0.653]
