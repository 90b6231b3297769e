# box_fetch: the original MotionBenchMaker's box_fetch problem for mbm's built-in Fetch (arm and
# torso); base and end-effector offsets are the original config's. The box is the original's
# (scene_box.yaml), not mbm's own (assets/scenes/box.yaml).
robot_description: package://mbm/assets/robots/fetch/fetch.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_fetch.yaml
scene: package://mbm/configs/scenes/box/scene_box.yaml
queries: package://mbm/configs/scenes/box/hard_queries_box.yaml
variation: package://mbm/configs/scenes/box/variation_box.yaml
sensors: package://mbm/configs/scenes/box/sensors_box.yaml
planning_group: arm_with_torso
samples: 100
base_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
