joint_trajectory:
  header:
    frame_id: ""
  joint_names: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  points:
    - positions: [1.5700000000000001, -1.5707, 0, -1.5707, -1.5700000000000001, 3.1400000000000001]
      time_from_start: 0
    - positions: [0.53098689745801242, -1.4239278696711777, 1.2074615641668953, -2.9214216628169698, -2.5362007381398692, 0.0069919417912037013]
      time_from_start: 0
