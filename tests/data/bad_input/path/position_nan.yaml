joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [.nan, -0.78500000000000003, 0, -2.3559999999999999, 0, 1.571, 0.78500000000000003]
      time_from_start: 0
    - positions: [0.67179428708417166, 0.70246388238232194, -0.72819038987069984, -2.0908255526376833, -2.8730322454990485, 2.1547243685495179, 1.1087298588953698]
      time_from_start: 0
