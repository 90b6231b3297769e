# box_ur5: the original MotionBenchMaker's box_ur5 problem for mbm's built-in UR5 + Robotiq in
# mbm's built-in environment; base and end-effector offsets, group and queries are the original
# config's. The box is the original's (scene_box.yaml), not mbm's own (assets/scenes/box.yaml).
robot_description: package://mbm/assets/robots/ur5/ur5.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_ur5.yaml
scene: package://mbm/configs/scenes/box/scene_box.yaml
queries: package://mbm/configs/scenes/box/easy_queries_box.yaml
variation: package://mbm/configs/scenes/box/variation_box.yaml
sensors: package://mbm/configs/scenes/box/sensors_box.yaml
planning_group: manipulator
samples: 100
base_offset:
  position: [0, 0, -1.1]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0.035, -0.045, 0]
  orientation: [0, 0, 0, 1]
