robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/assets/scenes/box.yaml
queries: package://mbm/configs/scenes/box/queries.yaml
variation: package://mbm/configs/scenes/box/variation.yaml
sensors: package://mbm/configs/scenes/box/sensors.yaml
planning_group: panda_arm
samples: 2
base_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.2710406591485372, -0.6530979720442611, -0.2710406591485372, 0.6530979720442611]
ee_dependency: false
mbm: [1, 2]
