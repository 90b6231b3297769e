joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [0, -0.78500000000000003, 0, -2.3559999999999999, 0, 1.571, 0.78500000000000003]
      time_from_start: 0
    - positions: [0.67191544601983355, 0.71253003875812027, -0.73098752052395488, -2.0861055101479593, -2.8855795377996478, 2.1417885865952684, 1.1184447216355957]
      time_from_start: 0
