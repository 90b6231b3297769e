joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [0, -