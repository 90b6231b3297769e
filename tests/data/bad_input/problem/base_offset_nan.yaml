# mbm's built-in box problem for its built-in Panda, in the original MotionBenchMaker's problem
# config format: `mbm generate configs/problems/box_panda.yaml --out DIR` needs nothing else.
# The box scene is already in the Panda's base frame, hence the identity base_offset.
robot_description: package://mbm/assets/robots/panda/panda.yaml
ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml
scene: package://mbm/assets/scenes/box.yaml
queries: package://mbm/configs/scenes/box/queries.yaml
variation: package://mbm/configs/scenes/box/variation.yaml
sensors: package://mbm/configs/scenes/box/sensors.yaml
planning_group: panda_arm
samples: 100
base_offset:
  position: [.nan, 0, 0]
  orientation: [0, 0, 0, 1]
# The grasp frame 8 cm beyond panda_link8 (between the fingertips), turned so that the
# fingers close across the grasp frame's y axis.
ee_offset:
  position: [0, 0, -0.08]
  orientation: [-0.271, -0.653, -0.271, 0.653]
