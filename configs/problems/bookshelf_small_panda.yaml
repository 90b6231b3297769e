# mbm's small bookshelf for its built-in Panda (the original's problem config format): the
# Panda reaches into the compartment for any of its three cans, from the front.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_small.yaml
queries: package://mbm/configs/scenes/bookshelf/all_queries_small.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_small.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_small.yaml
planning_group: panda_arm
samples: 100
# The shelf 0.2 m further away and 0.7 m lower than its file says (the original's offset):
# the bottom board's front edge 0.6 m in front of the Panda's base, its top face 0.32 m above.
base_offset:
  position: [0.2, 0, -0.7]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame (as the original's Panda configs): link8
# ends 8 cm along the query's x axis with the hand pointing along it, the fingers closing
# across the query's y axis.
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.271, -0.653, -0.271, 0.653]
