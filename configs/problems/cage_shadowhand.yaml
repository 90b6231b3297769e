# cage_shadowhand: the original MotionBenchMaker's cage_shadowhand problem for mbm's built-in KUKA
# + ShadowHand in mbm's built-in environment; base and end-effector offsets, group and queries are
# the original config's.
# The five fingertips cannot all meet the queries exactly (not even with the real hand): IK
# accepts the closest state within 0.5 of the tolerances (`ik_approximate`, mbm's extension of
# the format; the original's generator accepts such states too; configs/README.md).
robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: all_fingers
samples: 100
base_offset:
  position: [0, 0, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  - position: [0, 0, 0]
    orientation: [0, 0, -0.707, 0.707]
    ee_tip: ffdistal
  - position: [0.02, 0, 0]
    orientation: [0, 0, -0.707, 0.707]
    ee_tip: mfdistal
  - position: [0.04, 0, 0]
    orientation: [0, 0, -0.707, 0.707]
    ee_tip: rfdistal
  - position: [0.06, 0, 0]
    orientation: [0, 0, -0.707, 0.707]
    ee_tip: lfdistal
  # the original writes the zero quaternion [0, 0, 0, 0] here; mbm reads that as the identity
  - position: [-0.06, -0.05, 0.05]
    orientation: [0, 0, 0, 1]
    ee_tip: thdistal
ee_dependency: true
ik_approximate: 0.5
