robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: panda_arm
samples: 2
base_offset:
  position: [0, 0, -0.18]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0.13, -0.13, 0.11]
  orientation: [0, 0, 0.9237852448929422, 0.3829109835432867]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git b0352e6)
  source_config: package://mbm/configs/problems/cage_panda.yaml
  robot: package://mbm/assets/robots/panda/panda.yaml
  robot_name: panda
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
