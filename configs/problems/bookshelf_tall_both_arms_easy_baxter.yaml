# bookshelf_tall_both_arms_easy_baxter: the original MotionBenchMaker's
# bookshelf_tall_both_arms_easy_baxter problem for mbm's built-in Baxter in mbm's built-in
# environment; base and end-effector offsets, group and queries are the original config's. The
# shelf stays put (variation_tall_limited.yaml); only the cans move.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/bookshelf/scene_tall.yaml
queries: package://mbm/configs/scenes/bookshelf/easy_queries_tall.yaml
variation: package://mbm/configs/scenes/bookshelf/variation_tall_limited.yaml
sensors: package://mbm/configs/scenes/bookshelf/sensors_tall.yaml
planning_group: both_arms
samples: 100
base_offset:
  position: [0.5, 0, -1]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, 0, -0.25]
    orientation: [0, -0.707, 0, 0.707]
    ee_tip: left_gripper
  - position: [0, 0, -0.25]
    orientation: [0, -0.707, 0, 0.707]
    ee_tip: right_gripper
ee_dependency: false
