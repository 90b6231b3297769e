joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [0, -0.78500000000000003, 0, -2.3559999999999999, 0, 1.571, 0.78500000000000003]
      time_from_start: 0
    - positions: [0.89512215804103057, 0.91984847346100918, -0.63079748131584568, -1.6109703084377593, -2.7659941335361848, 2.3908305039325617, 1.0039942248814464]
      time_from_start: 0
