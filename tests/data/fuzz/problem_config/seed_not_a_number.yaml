robot_description: package://mbm/assets/robots/fetch/fetch.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_fetch.yaml
scene: package://mbm/configs/scenes/box/scene_box.yaml
queries: package://mbm/configs/scenes/box/hard_queries_box.yaml
variation: package://mbm/configs/scenes/box/variation_box.yaml
sensors: package://mbm/configs/scenes/box/sensors_box.yaml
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
  source_config: package://mbm/configs/problems/box_fetch.yaml
  robot: package://mbm/assets/robots/fetch/fetch.yaml
  robot_name: fetch
  seed: /bookshelf_thin_ur5.yaml
  robot: package://mbm/assets/robotfault
  planner_timeout: 10
  max_tries: 500
