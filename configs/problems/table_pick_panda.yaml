# mbm's table for its built-in Panda (the original's problem config format): the Panda
# picks the can among the clutter on the table, from its default state.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/table/scene_table.yaml
queries: package://mbm/configs/scenes/table/queries_pick_table.yaml
variation: package://mbm/configs/scenes/table/variation_table.yaml
sensors: package://mbm/configs/scenes/table/sensors_table.yaml
planning_group: panda_arm
samples: 100
# The table 0.1 m further away, 0.1 m to the left and 0.5 m lower (the original's offset):
# its front edge 0.55 m in front of the Panda's base, its top face 0.22 m above it.
base_offset:
  position: [0.1, 0.1, -0.5]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame (as the original's Panda configs): link8
# ends 8 cm along the query's x axis with the hand pointing along it, the fingers closing
# across the query's y axis.
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.271, -0.653, -0.271, 0.653]
