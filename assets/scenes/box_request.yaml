# Motion plan request for the built-in box scene (box.yaml), in the layout of the original
# MotionBenchMaker's requestNNNN.yaml (moveit_msgs/MotionPlanRequest).
# Start: the Panda's 'ready' state, fingers open at 0.035 m.
# Goal (joint constraints, radians): the hand reaching into the box from the front, under
# the open lid: panda_hand's origin at (0.62, 0.08, 0.32) m in the world, i.e. straight
# above the can's axis, gripper pointing down with its fingers along world y and the
# fingertips about 7 cm above the can's top. Solved by damped least squares on the Panda's
# kinematics; checked collision-free with both the built-in primitive Panda and the real
# mesh Panda: nearest obstacle at the goal is the can (6.7 cm), then the lid (7.5 cm
# built-in, 9.9 cm meshes); every wall is more than 9 cm away.
workspace_parameters:
  header:
    frame_id: world
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.035, 0.035]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.0831
      - joint_name: panda_joint2
        position: 0.3488
      - joint_name: panda_joint3
        position: 0.0488
      - joint_name: panda_joint4
        position: -1.8953
      - joint_name: panda_joint5
        position: -0.0213
      - joint_name: panda_joint6
        position: 2.2436
      - joint_name: panda_joint7
        position: 0.9276
pipeline_id: ompl
planner_id: RRTConnect
group_name: panda_arm
num_planning_attempts: 1
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
