# table_bars_baxter: the original MotionBenchMaker's table_bars_baxter problem for mbm's built-in Baxter in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: both_arms
samples: 100
base_offset:
  position: [0.35, 0, -0.1]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, -0.05, 0]
    orientation: [0, -0.707, 0, 0.707]
    ee_tip: left_gripper
  - position: [0, 0.05, 0]
    orientation: [0, -0.707, 0, 0.707]
    ee_tip: right_gripper
ee_dependency: false
