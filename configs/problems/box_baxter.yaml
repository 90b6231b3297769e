# box_baxter: the original MotionBenchMaker's box_baxter problem for mbm's built-in Baxter in
# mbm's built-in environment; base and end-effector offsets, group and queries are the original
# config's. The box is the original's (scene_box.yaml), not mbm's own (assets/scenes/box.yaml).
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/box/scene_box.yaml
queries: package://mbm/configs/scenes/box/hard_queries_box.yaml
variation: package://mbm/configs/scenes/box/variation_box.yaml
sensors: package://mbm/configs/scenes/box/sensors_box.yaml
planning_group: right_arm
samples: 100
base_offset:
  position: [0.3, -0.2, -0.95]
  orientation: [0, 0, 0.707, -0.707]
ee_offset:
  position: [0, 0, -0.15]
  orientation: [0, -0.707, 0, 0.707]
