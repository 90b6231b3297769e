joint_trajectory:
  header:
    frame_id: ""
  joint_names: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  points:
    - positions: [0, -0.78500000000000003, 0, -2.3559999999999999, 0, 1.571, 0.78500000000000003]
      time_from_start: 0
    - positions: [-1.6697938429610633, -1.0493218751184383, 2.5599511398134229, -1.1577968824221374, -2.7660598259173854, 2.6518113178352425, 0.95824927085894807]
      time_from_start: 0
