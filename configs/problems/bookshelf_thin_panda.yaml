# mbm's thin bookshelf for its built-in Panda (the original's problem config format): the
# Panda reaches into the narrow compartments for any of the cans Can1..Can9, from the front.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_thin.yaml
queries: package://mbm/configs/scenes/bookshelf/all_queries_thin.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_thin.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_thin.yaml
planning_group: panda_arm
samples: 100
# The shelf 0.1 m nearer and 0.7 m lower (the original's offset): its front legs 0.6 m in
# front of the Panda's base, the boards from 0.35 m below the base to 0.9 m above it.
base_offset:
  position: [-0.1, 0, -0.7]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame (as the original's Panda configs): link8
# ends 8 cm along the query's x axis with the hand pointing along it, the fingers closing
# across the query's y axis.
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.271, -0.653, -0.271, 0.653]
