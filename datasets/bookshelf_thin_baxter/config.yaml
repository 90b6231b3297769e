robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_thin.yaml
queries: package://mbm/configs/scenes/bookshelf/hard_queries_thin.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_thin.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_thin.yaml
planning_group: left_arm
samples: 2
base_offset:
  position: [0.1, 0, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, -0.25]
  orientation: [0, -0.7071067811865477, 0, 0.7071067811865475]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git 77c6a68)
  source_config: package://mbm/configs/problems/bookshelf_thin_baxter.yaml
  robot: package://mbm/assets/robots/baxter/baxter.yaml
  robot_name: baxter
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
