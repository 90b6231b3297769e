# table_under_pick_shadowhand: the original MotionBenchMaker's table_under_pick_shadowhand problem
# for mbm's built-in KUKA + ShadowHand in mbm's built-in environment; base offset, the fingers'
# offsets, group and queries are the original config's; the thumb's offset is the hand's own.
# The five fingertips cannot all meet the queries exactly (not even with the real hand): IK
# accepts the closest state within 0.5 of the tolerances (`ik_approximate`, mbm's extension of
# the format; the original's generator accepts such states too; configs/README.md).
# Thumb: the original's offset (position [-0.02, -0.13, 0.02], 170 degrees about z) is out of
# the thumb's reach. The closest states to it press the four fingers together (their J4 at the
# limits), where the built-in hand's distal links touch, so no problem was made. mbm's thumb
# offset is where the thumb is relative to the first fingertip in this posture: fingers flexed
# alike and not spread (J4 0, J3 1.4, J2 0.3, J1 0.1), thumb KTHJ5 -0.89, THJ4 1.062, THJ3 0.2,
# THJ2 -0.45, THJ1 1.3, the real hand's IK thumb moved inside its limits
# (tests/unit/generate/builtin_robot_configs_test.cpp checks it).
robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/table/scene_table.yaml
queries: package://mbm/configs/scenes/table/queries_under_pick_table_shadow.yaml
variation: package://mbm/configs/scenes/table/variation_table.yaml
sensors: package://mbm/configs/scenes/table/sensors_table.yaml
planning_group: all_fingers
samples: 100
base_offset:
  position: [0, 0, -0.3]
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
  - position: [-0.0395, -0.1005, 0.0353]
    orientation: [0.1542, 0.1188, 0.8598, 0.4721]
    ee_tip: thdistal
ee_dependency: true
ik_approximate: 0.5
