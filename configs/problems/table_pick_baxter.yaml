# table_pick_baxter: the original MotionBenchMaker's table_pick_baxter problem for mbm's built-in Baxter in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/table/scene_table.yaml
queries: package://mbm/configs/scenes/table/queries_pick_table.yaml
variation: package://mbm/configs/scenes/table/variation_table.yaml
sensors: package://mbm/configs/scenes/table/sensors_table.yaml
planning_group: left_arm
samples: 100
base_offset:
  position: [0.15, 0, -0.4]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, -0.25]
  orientation: [0, -0.707, 0, 0.707]
