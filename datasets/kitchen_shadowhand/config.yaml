robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/kitchen/kitchen.urdf
queries: package://mbm/configs/scenes/kitchen/hard_queries.yaml
variation: package://mbm/configs/scenes/kitchen/variation.yaml
sensors: package://mbm/configs/scenes/kitchen/sensors.yaml
planning_group: finger_ff
samples: 2
base_offset:
  position: [0.2, 0.4, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_dependency: false
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git 1233a92)
  source_config: package://mbm/configs/problems/kitchen_shadowhand.yaml
  robot: package://mbm/assets/robots/shadowhand/shadowhand.yaml
  robot_name: shadowhand
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
