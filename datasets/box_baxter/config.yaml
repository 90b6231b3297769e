robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/box/scene_box.yaml
queries: package://mbm/configs/scenes/box/hard_queries_box.yaml
variation: package://mbm/configs/scenes/box/variation_box.yaml
sensors: package://mbm/configs/scenes/box/sensors_box.yaml
planning_group: right_arm
samples: 2
base_offset:
  position: [0.3, -0.2, -0.95]
  orientation: [0, 0, -0.7071067811865477, 0.7071067811865475]
ee_offset:
  position: [0, 0, -0.15]
  orientation: [0, -0.7071067811865477, 0, 0.7071067811865475]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git c2afe25)
  source_config: package://mbm/configs/problems/box_baxter.yaml
  robot: package://mbm/assets/robots/baxter/baxter.yaml
  robot_name: baxter
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
