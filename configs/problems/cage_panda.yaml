# mbm's cage for its built-in Panda (the original's problem config format): the Panda
# reaches in between the two front bars to the cube on the cage's floor.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: panda_arm
samples: 100
# The cage 0.18 m lower (the original's offset): its floor's top face 0.28 m above the
# Panda's base, the slot between the bars from 0.44 to 0.70 m.
base_offset:
  position: [0, 0, -0.18]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame, the original's Panda offset for the
# cage: with the cage's query (0.21 m above the cube, x axis down) panda_link8 ends 18 cm
# below the query point and 11 cm short of it towards the robot, the hand pointing
# horizontally into the cage.
ee_offset:
  position: [0.13, -0.13, 0.11]
  orientation: [0, 0, 0.924, 0.383]
