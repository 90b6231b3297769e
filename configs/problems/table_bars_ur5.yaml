# table_bars_ur5: the original MotionBenchMaker's table_bars_ur5 problem for mbm's built-in UR5 +
# Robotiq in mbm's built-in environment; base and end-effector offsets, group and queries are the
# original config's.
robot_description: package://mbm/assets/robots/ur5/ur5.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_ur5.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/single_arm_queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: manipulator
samples: 100
base_offset:
  position: [0.7, 0, 0.15]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0.4, 0, -0.42]
  orientation: [0, 0, 0, 1]
