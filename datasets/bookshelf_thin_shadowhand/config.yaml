robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_thin.yaml
queries: package://mbm/configs/scenes/bookshelf/easy_queries_thin_shadow.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_thin.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_thin.yaml
planning_group: all_fingers
samples: 2
base_offset:
  position: [0, 0, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: ffdistal
  - position: [0.02, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: mfdistal
  - position: [0.04, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: rfdistal
  - position: [0.06, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: lfdistal
  - position: [-0.02, -0.13, 0.02]
    orientation: [0, 0, 0.9962067343482919, 0.08701805812078453]
    ee_tip: thdistal
ee_dependency: true
ik_approximate: 0.5
mbm:
  version: OMPL 1.5.2, mbm 0.1.0 (git 1233a92)
  source_config: package://mbm/configs/problems/bookshelf_thin_shadowhand.yaml
  robot: package://mbm/assets/robots/shadowhand/shadowhand.yaml
  robot_name: shadowhand
  seed: 1
  samples: 2
  verify: true
  planner: RRTConnectkConfigDefault
  planner_timeout: 10
  max_tries: 500
