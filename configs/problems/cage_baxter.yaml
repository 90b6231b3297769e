# cage_baxter: the original MotionBenchMaker's cage_baxter problem for mbm's built-in Baxter in mbm's
# built-in environment; base and end-effector offsets are the original config's.
robot_description: package://mbm/assets/robots/baxter/baxter.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_baxter.yaml
scene: package://mbm/configs/scenes/cage/scene_cage.yaml
queries: package://mbm/configs/scenes/cage/queries_cage.yaml
variation: package://mbm/configs/scenes/cage/variation_cage.yaml
sensors: package://mbm/configs/scenes/cage/sensors_cage.yaml
planning_group: right_arm
samples: 100
base_offset:
  position: [0.48, 0, -0.48]
  orientation: [0, 0, 0, 1]
ee_offset:
  position: [-0.175, -0.01, -0.09]
  orientation: [0, -0.216, 0, 0.976]
