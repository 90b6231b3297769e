# table_bars_shadowhand: the original MotionBenchMaker's table_bars_shadowhand problem for mbm's
# built-in KUKA + ShadowHand in mbm's built-in environment; base and end-effector offsets, group
# and queries are the original config's.
# The five fingertips cannot all meet the queries exactly (not even with the real hand): IK
# accepts the closest state within 0.5 of the tolerances (`ik_approximate`, mbm's extension of
# the format; the original's generator accepts such states too; configs/README.md).
# With today's built-in hand even so no problem is made: the fingertips' offsets (2 cm apart) put
# its distal links' primitives into each other (configs/README.md).
robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/table_bars/table_bars.urdf
queries: package://mbm/configs/scenes/table_bars/single_arm_queries.yaml
variation: package://mbm/configs/scenes/table_bars/variation.yaml
sensors: package://mbm/configs/scenes/table_bars/sensors.yaml
planning_group: all_fingers
samples: 100
base_offset:
  position: [0.2, 0, 0]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: ffdistal
  - position: [0.02, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: mfdistal
  - position: [0.04, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: rfdistal
  - position: [0.06, 0, 0]
    orientation: [0, 0, 0, 1]
    ee_tip: lfdistal
  - position: [-0.02, -0.13, 0.02]
    orientation: [0.0, 0.0, 0.996, 0.087]
    ee_tip: thdistal
ee_dependency: true
ik_approximate: 0.5
