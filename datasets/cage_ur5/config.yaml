robot_description: package://mbm/assets/robots/ur5/ur5.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_ur5.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: manipulator
samples: 2
base_offset:
  position: [0, 0, -0.8]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0.035, -0.045, 0]
  orientation: [0, 0, 0, 1]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git c2afe25)
  source_config: package://mbm/configs/problems/cage_ur5.yaml
  robot: package://mbm/assets/robots/ur5/ur5.yaml
  robot_name: ur5_robotiq85
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
