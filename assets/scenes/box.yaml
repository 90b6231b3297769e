# mbm's built-in box scene: an open box on the floor in front of the Panda, its lid hinged
# at the back and propped open at 60 degrees, and a can standing inside. A MoveIt
# PlanningScene in the layout of the original MotionBenchMaker's scene files.
# World frame = the Panda's base (panda_link0) on the floor; metres; quaternions [x, y, z, w].
# Box: 0.50 m deep (x 0.35..0.85), 0.64 m wide (y -0.32..0.32); walls 0.02 m thick; floor
# plate 0.02 m; side and back walls 0.35 m above the plate, the front wall only 0.20 m so
# the arm can reach in over it under the lid.
name: box
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.035, 0.035]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: can
      header: {frame_id: world}
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.033]  # height, radius
      primitive_poses:
        - position: [0.62, 0.08, 0.08]  # standing on the plate (top at z = 0.14)
          orientation: [0, 0, 0, 1]
    - id: base
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.6, 0, 0.01]
          orientation: [0, 0, 0, 1]
    - id: side_left
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.6, -0.31, 0.195]
          orientation: [0, 0, 0, 1]
    - id: side_right
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.5, 0.02, 0.35]
      primitive_poses:
        - position: [0.6, 0.31, 0.195]
          orientation: [0, 0, 0, 1]
    - id: side_front
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.2]
      primitive_poses:
        - position: [0.36, 0, 0.12]
          orientation: [0, 0, 0, 1]
    - id: side_back
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.02, 0.6, 0.35]
      primitive_poses:
        - position: [0.84, 0, 0.195]
          orientation: [0, 0, 0, 1]
    - id: side_cap  # the lid: 0.5 x 0.64, hinged on the back wall's top edge, 60 degrees open
      header: {frame_id: world}
      primitives:
        - type: box
          dimensions: [0.5, 0.64, 0.02]
      primitive_poses:
        - position: [0.725, 0, 0.5865]
          orientation: [0, 0.5, 0, 0.8660254]
