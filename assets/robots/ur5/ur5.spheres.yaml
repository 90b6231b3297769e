# Spheres enclosing the collision geometry of each link of robot 'ur5_robotiq85' (link frames,
# metres): every point of a link's collision geometry lies in one of the link's spheres.
# Written by mbm robot fit-spheres; valid while the geometry's fingerprint is this one.
robot: ur5_robotiq85
fingerprint: "0a7d41109e946d39"
sphere_count: 79
links:
  - link: offset_link
    spheres: []
  - link: base_link
    geometry_volume: 0.000461186
    sphere_volume: 0.001361402
    spheres:  # x y z radius
      - [-0.000003, -0.067636, 0.009, 0.044474]
      - [-0.039745, -0.034752, 0.008999, 0.033342]
      - [-0.060264, 0.000335, 0.008999, 0.032058]
      - [-0.00186, 0.000399, 0.009, 0.034552]
      - [0.043219, -0.03337, 0.009, 0.035477]
      - [-0.040051, 0.032522, 0.009, 0.032177]
      - [-0.01134, 0.055048, 0.009, 0.033803]
      - [0.051781, 0.007297, 0.009001, 0.035321]
      - [0.032586, 0.046009, 0.009, 0.035576]
  - link: shoulder_link
    geometry_volume: 0.002107559
    sphere_volume: 0.005346155
    spheres:  # x y z radius
      - [0.000048, 0.005377, -0.005053, 0.108472]
  - link: upper_arm_link
    geometry_volume: 0.007676113
    sphere_volume: 0.01188953
    spheres:  # x y z radius
      - [0.000413, 0.001289, 0.334509, 0.090624]
      - [-0.000714, 0.001668, 0.423606, 0.093678]
      - [0, 0.001699, 0.002813, 0.094588]
      - [-0.000221, 0.000019, 0.129849, 0.081261]
      - [-0.000234, 0.000034, 0.226275, 0.072626]
  - link: forearm_link
    geometry_volume: 0.003495245
    sphere_volume: 0.005463838
    spheres:  # x y z radius
      - [0, -0.004838, 0.39225, 0.071094]
      - [0, 0.007428, 0, 0.076892]
      - [0, 0.005129, 0.047053, 0.063193]
      - [0.000066, 0.00539, 0.113094, 0.051697]
      - [-0.000011, 0.000016, 0.177146, 0.054032]
      - [-0.000016, 0.000014, 0.239552, 0.046265]
      - [-0.00002, 0.000014, 0.301959, 0.054032]
  - link: wrist_1_link
    geometry_volume: 0.000737747
    sphere_volume: 0.001795071
    spheres:  # x y z radius
      - [0.000145, 0.09, -0.031507, 0.064679]
      - [0.000145, 0.09, 0.021831, 0.064679]
  - link: wrist_2_link
    geometry_volume: 0.000732191
    sphere_volume: 0.001778109
    spheres:  # x y z radius
      - [-0.000098, -0.031516, 0.091266, 0.064452]
      - [-0.000098, 0.021828, 0.091266, 0.064452]
  - link: wrist_3_link
    geometry_volume: 0.000196551
    sphere_volume: 0.000388023
    spheres:  # x y z radius
      - [0.000443, 0.064575, 0.002804, 0.045247]
  - link: ee_link
    geometry_volume: 0.000001
    sphere_volume: 0.000002722
    spheres:  # x y z radius
      - [-0.01, 0, 0, 0.008662]
  - link: fts_robotside
    geometry_volume: 0.000206008
    sphere_volume: 0.000369245
    spheres:  # x y z radius
      - [0, -0.02075, 0, 0.044505]
  - link: robotiq_force_torque_frame_id
    spheres: []
  - link: fts_toolside
    spheres: []
  - link: robotiq_85_base_link
    geometry_volume: 0.000357302
    sphere_volume: 0.000718371
    spheres:  # x y z radius
      - [0, 0, 0.016577, 0.043667]
      - [0, 0, 0.064523, 0.048927]
  - link: robotiq_85_left_inner_knuckle_link
    geometry_volume: 0.000040845
    sphere_volume: 0.000091193
    spheres:  # x y z radius
      - [0.032363, -0.01025, 0.042574, 0.016372]
      - [0.020522, -0.01025, 0.026997, 0.015272]
      - [0.03344, 0.01025, 0.04399, 0.015272]
      - [0.022675, 0.01025, 0.029829, 0.015272]
      - [0.010834, -0.01025, 0.014253, 0.014309]
      - [0.001146, -0.01025, 0.001508, 0.015272]
      - [0.011911, 0.01025, 0.015669, 0.015272]
      - [0.001146, 0.01025, 0.001508, 0.015272]
  - link: robotiq_85_left_finger_tip_link
    geometry_volume: 0.000024614
    sphere_volume: 0.000050325
    spheres:  # x y z radius
      - [0.00048, 0, -0.00061, 0.01391]
      - [-0.001865, 0, 0.010611, 0.015607]
      - [0.016082, 0, -0.005355, 0.014526]
      - [-0.001865, 0, 0.02383, 0.015124]
      - [-0.001865, 0, 0.03744, 0.01579]
  - link: robotiq_85_left_knuckle_link
    geometry_volume: 0.000016551
    sphere_volume: 0.000036441
    spheres:  # x y z radius
      - [-0.003638, 0, 0, 0.011742]
      - [0.008516, 0, 0, 0.013001]
      - [0.026439, 0, 0.003086, 0.018502]
  - link: robotiq_85_left_finger_link
    geometry_volume: 0.000024972
    sphere_volume: 0.000051633
    spheres:  # x y z radius
      - [0.00005, -0.00725, 0.000813, 0.012743]
      - [0.000973, -0.00725, 0.015946, 0.013008]
      - [0.001923, -0.00725, 0.031506, 0.013008]
      - [0.00005, 0.00725, 0.000813, 0.012743]
      - [0.000973, 0.00725, 0.015946, 0.013008]
      - [0.001923, 0.00725, 0.031506, 0.013008]
      - [0.002846, -0.00725, 0.046639, 0.012743]
      - [0.002846, 0.00725, 0.046639, 0.012743]
  - link: robotiq_85_right_inner_knuckle_link
    geometry_volume: 0.000040845
    sphere_volume: 0.000091193
    spheres:  # x y z radius
      - [0.032363, -0.01025, 0.042574, 0.016372]
      - [0.020522, -0.01025, 0.026997, 0.015272]
      - [0.03344, 0.01025, 0.04399, 0.015272]
      - [0.022675, 0.01025, 0.029829, 0.015272]
      - [0.010834, -0.01025, 0.014253, 0.014309]
      - [0.001146, -0.01025, 0.001508, 0.015272]
      - [0.011911, 0.01025, 0.015669, 0.015272]
      - [0.001146, 0.01025, 0.001508, 0.015272]
  - link: robotiq_85_right_finger_tip_link
    geometry_volume: 0.000024614
    sphere_volume: 0.000050325
    spheres:  # x y z radius
      - [0.00048, 0, -0.00061, 0.01391]
      - [-0.001865, 0, 0.010611, 0.015607]
      - [0.016082, 0, -0.005355, 0.014526]
      - [-0.001865, 0, 0.02383, 0.015124]
      - [-0.001865, 0, 0.03744, 0.01579]
  - link: robotiq_85_right_knuckle_link
    geometry_volume: 0.000016551
    sphere_volume: 0.000036441
    spheres:  # x y z radius
      - [-0.003638, 0, 0, 0.011742]
      - [0.008516, 0, 0, 0.013001]
      - [0.026439, 0, 0.003086, 0.018502]
  - link: robotiq_85_right_finger_link
    geometry_volume: 0.000024972
    sphere_volume: 0.000051633
    spheres:  # x y z radius
      - [0.00005, -0.00725, 0.000813, 0.012743]
      - [0.000973, -0.00725, 0.015946, 0.013008]
      - [0.001923, -0.00725, 0.031506, 0.013008]
      - [0.00005, 0.00725, 0.000813, 0.012743]
      - [0.000973, 0.00725, 0.015946, 0.013008]
      - [0.001923, 0.00725, 0.031506, 0.013008]
      - [0.002846, -0.00725, 0.046639, 0.012743]
      - [0.002846, 0.00725, 0.046639, 0.012743]
  - link: tool0
    spheres: []
