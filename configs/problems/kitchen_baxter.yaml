# kitchen_baxter: the original MotionBenchMaker's kitchen_baxter problem for mbm's built-in Baxter in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/kitchen/kitchen.urdf
queries: package://mbm/configs/scenes/kitchen/hard_queries.yaml
variation: package://mbm/configs/scenes/kitchen/variation.yaml
sensors: package://mbm/configs/scenes/kitchen/sensors.yaml
planning_group: right_arm
samples: 100
base_offset:
  position: [0.5, 0, -0.7]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [0, 0, -0.05]
  orientation: [0, -0.707, 0, 0.707]
