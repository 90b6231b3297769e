# kitchen_shadowhand: the original MotionBenchMaker's kitchen_shadowhand problem for mbm's built-in KUKA + ShadowHand in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/shadowhand/shadowhand.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_shadowhand.yaml
scene: package://mbm/configs/scenes/kitchen/kitchen.urdf
queries: package://mbm/configs/scenes/kitchen/hard_queries.yaml
variation: package://mbm/configs/scenes/kitchen/variation.yaml
sensors: package://mbm/configs/scenes/kitchen/sensors.yaml
planning_group: finger_ff
samples: 100
base_offset:
  position: [0.2, 0.4, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, 0]
  orientation: [0, 0, 0, 1]
