# table_bars_fetch: the original MotionBenchMaker's table_bars_fetch problem for mbm's built-in Fetch (arm and
# torso) in mbm's built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/fetch/fetch.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_fetch.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/single_arm_queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: arm_with_torso
samples: 100
base_offset:
  position: [0.3, 0, 0.2]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
