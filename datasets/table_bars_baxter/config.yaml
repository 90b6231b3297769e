robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: both_arms
samples: 2
base_offset:
  position: [0.35, 0, -0.1]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, -0.05, 0]
    orientation: [0, -0.7071067811865477, 0, 0.7071067811865475]
    ee_tip: left_gripper
  - position: [0, 0.05, 0]
    orientation: [0, -0.7071067811865477, 0, 0.7071067811865475]
    ee_tip: right_gripper
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git 77c6a68)
  source_config: package://mbm/configs/problems/table_bars_baxter.yaml
  robot: package://mbm/assets/robots/baxter/baxter.yaml
  robot_name: baxter
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
