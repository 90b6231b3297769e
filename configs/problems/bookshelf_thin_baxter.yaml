# bookshelf_thin_baxter: the original MotionBenchMaker's bookshelf_thin_baxter problem for mbm's built-in Baxter in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_thin.yaml
queries: package://mbm/configs/scenes/bookshelf/hard_queries_thin.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_thin.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_thin.yaml
planning_group: left_arm
samples: 100
base_offset:
  position: [0.1, 0, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, -0.25]
  orientation: [0, -0.707, 0, 0.707]
