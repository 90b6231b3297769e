joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [0, -0.78500000000000003, 0, -2.3559999999999999, 0, 1.571, 0.78500000000000003]
      time_from_start: 0
    - positions: [-1.6432181933144883, -1.0666670222766699, 2.5142981247185907, -1.1532498024393336, -2.7560601466598849, 2.6617539203375986, 0.990984525140849]
      time_from_start: 0
