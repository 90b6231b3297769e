# bookshelf_tall_fetch: the original MotionBenchMaker's bookshelf_tall_fetch problem for mbm's built-in Fetch (arm and
# torso) in mbm's built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/fetch/fetch.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_fetch.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_tall.yaml
queries: package://mbm/configs/scenes/bookshelf/hard_queries_tall.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_tall.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_tall.yaml
planning_group: arm_with_torso
samples: 100
base_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
