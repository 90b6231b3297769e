robot_description: package://mbm/assets/robots/fetch/fetch.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_fetch.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_tall.yaml
queries: package://mbm/configs/scenes/bookshelf/hard_queries_tall.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_tall.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_tall.yaml
planning_group: arm_with_torso
samples: 2
base_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git bd91d16)
  source_config: package://mbm/configs/problems/bookshelf_tall_fetch.yaml
  robot: package://mbm/assets/robots/fetch/fetch.yaml
  robot_name: fetch
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
