# kitchen_ur5: the original MotionBenchMaker's kitchen_ur5 problem for mbm's built-in UR5 +
# Robotiq in mbm's built-in environment; base and end-effector offsets, group and queries are the
# original config's.
robot_description: package://mbm/assets/robots/ur5/ur5.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_ur5.yaml
scene: package://mbm/configs/scenes/kitchen/kitchen.urdf
queries: package://mbm/configs/scenes/kitchen/hard_queries.yaml
variation: package://mbm/configs/scenes/kitchen/variation.yaml
sensors: package://mbm/configs/scenes/kitchen/sensors.yaml
planning_group: manipulator
samples: 100
base_offset:
  position: [0, 0, 0.1]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, -0.045, 0]
  orientation: [0, 0, 0, 1]
