# mbm's tall bookshelf for its built-in Panda (the original's problem config format): the
# Panda reaches into one of the three compartments for any of the nine cans, from the front.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_tall.yaml
queries: package://mbm/configs/scenes/bookshelf/all_queries_tall.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_tall.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_tall.yaml
planning_group: panda_arm
samples: 100
# The shelf 0.3 m further away and 0.7 m lower (the original's offset): the boards' front
# edges 0.7 m in front of the Panda's base, the boards at 0, 0.3, 0.6 and 0.9 m above it.
base_offset:
  position: [0.3, 0, -0.7]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame (as the original's Panda configs): link8
# ends 8 cm along the query's x axis with the hand pointing along it, the fingers closing
# across the query's y axis.
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.271, -0.653, -0.271, 0.653]
