# mbm's kitchen for its built-in Panda (the original's problem config format): the Panda
# reaches from the wall cupboard to the dishwasher (the hard queries), the kitchen's doors
# drawn open at random.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/kitchen/kitchen.urdf
queries: package://mbm/configs/scenes/kitchen/hard_queries.yaml
variation: package://mbm/configs/scenes/kitchen/variation.yaml
sensors: package://mbm/configs/scenes/kitchen/sensors.yaml
planning_group: panda_arm
samples: 100
# The kitchen 0.2 m further away, 0.4 m to the left and 0.7 m lower (the original's offset):
# the units' fronts 0.55 m in front of the Panda's base, the worktop 0.18 m above it.
base_offset:
  position: [0.2, 0.4, -0.7]
  orientation: [0, 0, 0, 1]
# ee_offset: the query frame in panda_link8's frame, the original's Panda offset for the
# kitchen: panda_link8 ends 0.28 m to the query frame's -y (and 3 cm back), the hand
# pointing along the query's x axis, into the units.
ee_offset:
  position: [0.2, 0.2, 0.03]
  orientation: [-0.271, -0.653, -0.271, 0.653]
