robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: right_arm
samples: 2
base_offset:
  position: [0.48, 0, -0.48]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [-0.175, -0.01, -0.09]
  orientation: [0, -0.21608299180634105, 0, 0.9763750000138373]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git a50c57f)
  source_config: package://mbm/configs/problems/cage_baxter.yaml
  robot: package://mbm/assets/robots/baxter/baxter.yaml
  robot_name: baxter
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
