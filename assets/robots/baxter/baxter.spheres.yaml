# Spheres enclosing the collision geometry of each link of robot 'baxter' (link frames,
# metres): every point of a link's collision geometry lies in one of the link's spheres.
# Written by mbm robot fit-spheres; valid while the geometry's fingerprint is this one.
robot: baxter
fingerprint: "97909a7dd8a07f7a"
sphere_count: 171
links:
  - link: base
    spheres: []
  - link: torso
    geometry_volume: 0.097661546
    sphere_volume: 0.140894025
    spheres:  # x y z radius
      - [-0.044081, 0.000229, 0.041944, 0.248475]
      - [-0.057204, 0.000162, 0.26356, 0.249235]
      - [-0.081058, 0.000162, 0.471139, 0.244827]
  - link: head
    geometry_volume: 0.044602238
    sphere_volume: 0.044609537
    spheres:  # x y z radius
      - [-0.020007, 0.000001, -0.000008, 0.220012]
  - link: screen
    spheres: []
  - link: display
    spheres: []
  - link: left_arm_mount
    spheres: []
  - link: left_upper_shoulder
    geometry_volume: 0.003078509
    sphere_volume: 0.004227067
    spheres:  # x y z radius
      - [0, 0, 0.04083, 0.072591]
      - [0, 0, 0.115685, 0.068993]
      - [0, 0, 0.183735, 0.068993]
      - [0, 0, 0.24498, 0.065904]
  - link: left_lower_shoulder
    geometry_volume: 0.001357168
    sphere_volume: 0.00205821
    spheres:  # x y z radius
      - [0, 0, -0.029992, 0.067104]
      - [0, 0, 0.029992, 0.067104]
  - link: left_upper_elbow
    geometry_volume: 0.001210141
    sphere_volume: 0.001875916
    spheres:  # x y z radius
      - [0, 0, -0.080242, 0.065715]
      - [0, 0, -0.026758, 0.065715]
  - link: left_lower_elbow
    geometry_volume: 0.001130973
    sphere_volume: 0.001995761
    spheres:  # x y z radius
      - [0, 0, 0, 0.078104]
  - link: left_upper_forearm
    geometry_volume: 0.000995257
    sphere_volume: 0.00172549
    spheres:  # x y z radius
      - [0, 0, -0.044, 0.074406]
  - link: left_lower_forearm
    geometry_volume: 0.001130973
    sphere_volume: 0.001995761
    spheres:  # x y z radius
      - [0, 0, 0, 0.078104]
  - link: left_wrist
    geometry_volume: 0.001866106
    sphere_volume: 0.002845037
    spheres:  # x y z radius
      - [0, 0, -0.04125, 0.072828]
      - [0, 0, 0.04125, 0.072828]
  - link: left_hand
    geometry_volume: 0.000233232
    sphere_volume: 0.00041427
    spheres:  # x y z radius
      - [-0.000002, -0.000002, -0.0232, 0.046245]
  - link: left_gripper_base
    geometry_volume: 0.000264208
    sphere_volume: 0.000374414
    spheres:  # x y z radius
      - [0, -0.035, 0, 0.032659]
      - [0, -0.005, 0, 0.032659]
      - [0, 0.03, 0, 0.035237]
  - link: l_gripper_l_finger
    geometry_volume: 0.0000085
    sphere_volume: 0.000020352
    spheres:  # x y z radius
      - [-0.005, -0.023, 0.0083, 0.011058]
      - [-0.005, -0.01175, 0.0083, 0.011677]
      - [-0.005, -0.0005, 0.0083, 0.011058]
      - [-0.005, 0.0095, 0.0083, 0.011058]
      - [-0.005, 0.01825, 0.0083, 0.010552]
  - link: l_gripper_l_finger_2
    geometry_volume: 0.000015215
    sphere_volume: 0.000041737
    spheres:  # x y z radius
      - [0, 0.01725, 0.013602, 0.011919]
      - [0, 0.01725, 0.030507, 0.011919]
      - [0, 0.01725, 0.047412, 0.011919]
      - [0, 0.01725, 0.0615, 0.010117]
      - [0, 0.01725, 0.075588, 0.011919]
      - [0, 0.01725, 0.092493, 0.011919]
      - [0, 0.01725, 0.109398, 0.011919]
  - link: l_gripper_l_finger_tip
    geometry_volume: 0.000010101
    sphere_volume: 0.000029568
    spheres:  # x y z radius
      - [-0.01365, -0.0045, -0.0274, 0.010091]
      - [-0.01365, -0.0045, -0.015, 0.010213]
      - [0, -0.0045, -0.02635, 0.01007]
      - [0.00105, -0.0045, -0.0129, 0.010213]
      - [-0.01365, -0.0045, -0.0026, 0.010091]
      - [0.00105, -0.0045, -0.00155, 0.009493]
      - [0.01365, -0.0045, -0.0274, 0.010091]
      - [0.01365, -0.0045, -0.015, 0.010213]
      - [0.0147, -0.0045, -0.0026, 0.009354]
  - link: l_gripper_r_finger
    geometry_volume: 0.0000085
    sphere_volume: 0.000020352
    spheres:  # x y z radius
      - [0.005, -0.017, 0.0083, 0.011058]
      - [0.005, -0.00575, 0.0083, 0.011677]
      - [0.005, 0.0055, 0.0083, 0.011058]
      - [0.005, 0.0155, 0.0083, 0.011058]
      - [0.005, 0.02425, 0.0083, 0.010552]
  - link: l_gripper_r_finger_2
    geometry_volume: 0.000015215
    sphere_volume: 0.000041737
    spheres:  # x y z radius
      - [0, -0.01725, 0.013602, 0.011919]
      - [0, -0.01725, 0.030507, 0.011919]
      - [0, -0.01725, 0.047412, 0.011919]
      - [0, -0.01725, 0.064318, 0.011919]
      - [0, -0.01725, 0.081223, 0.011919]
      - [0, -0.01725, 0.09531, 0.010117]
      - [0, -0.01725, 0.109398, 0.011919]
  - link: l_gripper_r_finger_tip
    geometry_volume: 0.000010101
    sphere_volume: 0.000029568
    spheres:  # x y z radius
      - [-0.01365, 0.0045, -0.0274, 0.010091]
      - [-0.01365, 0.0045, -0.015, 0.010213]
      - [0, 0.0045, -0.02635, 0.01007]
      - [0.00105, 0.0045, -0.0129, 0.010213]
      - [-0.01365, 0.0045, -0.0026, 0.010091]
      - [0.00105, 0.0045, -0.00155, 0.009493]
      - [0.01365, 0.0045, -0.0274, 0.010091]
      - [0.01365, 0.0045, -0.015, 0.010213]
      - [0.0147, 0.0045, -0.0026, 0.009354]
  - link: left_gripper
    spheres: []
  - link: left_upper_forearm_visual
    geometry_volume: 0.003076248
    sphere_volume: 0.004222977
    spheres:  # x y z radius
      - [0, 0, 0.0408, 0.072574]
      - [0, 0, 0.1156, 0.068981]
      - [0, 0, 0.1836, 0.068981]
      - [0, 0, 0.2448, 0.065895]
  - link: left_upper_elbow_visual
    geometry_volume: 0.003087557
    sphere_volume: 0.004240855
    spheres:  # x y z radius
      - [0, 0, 0.04095, 0.072659]
      - [0, 0, 0.116025, 0.069043]
      - [0, 0, 0.184275, 0.069043]
      - [0, 0, 0.2457, 0.065937]
  - link: pedestal
    geometry_volume: 0.051124012
    sphere_volume: 0.073150084
    spheres:  # x y z radius
      - [0, 0, -0.573217, 0.187533]
      - [0, 0, -0.392031, 0.187533]
      - [0, 0, -0.180647, 0.203843]
  - link: pedestal_2
    geometry_volume: 0.214586106
    sphere_volume: 0.435558174
    spheres:  # x y z radius
      - [-0.318764, -0.288923, -0.78539, 0.264183]
      - [-0.316206, -0.023026, -0.78539, 0.27113]
      - [-0.019426, -0.206465, -0.78539, 0.277454]
      - [-0.34179, 0.265897, -0.78539, 0.261252]
      - [-0.065478, 0.219845, -0.78539, 0.26746]
      - [0.256886, -0.265897, -0.78539, 0.261252]
      - [0.256886, 0.023026, -0.78539, 0.254183]
      - [0.23386, 0.288923, -0.78539, 0.264183]
  - link: right_arm_mount
    spheres: []
  - link: right_upper_shoulder
    geometry_volume: 0.003078509
    sphere_volume: 0.004227067
    spheres:  # x y z radius
      - [0, 0, 0.04083, 0.072591]
      - [0, 0, 0.115685, 0.068993]
      - [0, 0, 0.183735, 0.068993]
      - [0, 0, 0.24498, 0.065904]
  - link: right_lower_shoulder
    geometry_volume: 0.001357168
    sphere_volume: 0.00205821
    spheres:  # x y z radius
      - [0, 0, -0.029992, 0.067104]
      - [0, 0, 0.029992, 0.067104]
  - link: right_upper_elbow
    geometry_volume: 0.001210141
    sphere_volume: 0.001875916
    spheres:  # x y z radius
      - [0, 0, -0.080242, 0.065715]
      - [0, 0, -0.026758, 0.065715]
  - link: right_lower_elbow
    geometry_volume: 0.001130973
    sphere_volume: 0.001995761
    spheres:  # x y z radius
      - [0, 0, 0, 0.078104]
  - link: right_upper_forearm
    geometry_volume: 0.000995257
    sphere_volume: 0.00172549
    spheres:  # x y z radius
      - [0, 0, -0.044, 0.074406]
  - link: right_lower_forearm
    geometry_volume: 0.001130973
    sphere_volume: 0.001995761
    spheres:  # x y z radius
      - [0, 0, 0, 0.078104]
  - link: right_wrist
    geometry_volume: 0.001866106
    sphere_volume: 0.002845037
    spheres:  # x y z radius
      - [0, 0, -0.04125, 0.072828]
      - [0, 0, 0.04125, 0.072828]
  - link: right_hand
    geometry_volume: 0.000233232
    sphere_volume: 0.00041427
    spheres:  # x y z radius
      - [-0.000002, -0.000002, -0.0232, 0.046245]
  - link: right_gripper_base
    geometry_volume: 0.000264208
    sphere_volume: 0.000374414
    spheres:  # x y z radius
      - [0, -0.035, 0, 0.032659]
      - [0, -0.005, 0, 0.032659]
      - [0, 0.03, 0, 0.035237]
  - link: r_gripper_l_finger
    geometry_volume: 0.0000085
    sphere_volume: 0.000020352
    spheres:  # x y z radius
      - [-0.005, -0.023, 0.0083, 0.011058]
      - [-0.005, -0.01175, 0.0083, 0.011677]
      - [-0.005, -0.0005, 0.0083, 0.011058]
      - [-0.005, 0.0095, 0.0083, 0.011058]
      - [-0.005, 0.01825, 0.0083, 0.010552]
  - link: r_gripper_l_finger_2
    geometry_volume: 0.000015215
    sphere_volume: 0.000041737
    spheres:  # x y z radius
      - [0, 0.01725, 0.013602, 0.011919]
      - [0, 0.01725, 0.030507, 0.011919]
      - [0, 0.01725, 0.047412, 0.011919]
      - [0, 0.01725, 0.0615, 0.010117]
      - [0, 0.01725, 0.075588, 0.011919]
      - [0, 0.01725, 0.092493, 0.011919]
      - [0, 0.01725, 0.109398, 0.011919]
  - link: r_gripper_l_finger_tip
    geometry_volume: 0.000010101
    sphere_volume: 0.000029568
    spheres:  # x y z radius
      - [-0.01365, -0.0045, -0.0274, 0.010091]
      - [-0.01365, -0.0045, -0.015, 0.010213]
      - [0, -0.0045, -0.02635, 0.01007]
      - [0.00105, -0.0045, -0.0129, 0.010213]
      - [-0.01365, -0.0045, -0.0026, 0.010091]
      - [0.00105, -0.0045, -0.00155, 0.009493]
      - [0.01365, -0.0045, -0.0274, 0.010091]
      - [0.01365, -0.0045, -0.015, 0.010213]
      - [0.0147, -0.0045, -0.0026, 0.009354]
  - link: r_gripper_r_finger
    geometry_volume: 0.0000085
    sphere_volume: 0.000020352
    spheres:  # x y z radius
      - [0.005, -0.017, 0.0083, 0.011058]
      - [0.005, -0.00575, 0.0083, 0.011677]
      - [0.005, 0.0055, 0.0083, 0.011058]
      - [0.005, 0.0155, 0.0083, 0.011058]
      - [0.005, 0.02425, 0.0083, 0.010552]
  - link: r_gripper_r_finger_2
    geometry_volume: 0.000015215
    sphere_volume: 0.000041737
    spheres:  # x y z radius
      - [0, -0.01725, 0.013602, 0.011919]
      - [0, -0.01725, 0.030507, 0.011919]
      - [0, -0.01725, 0.047412, 0.011919]
      - [0, -0.01725, 0.064318, 0.011919]
      - [0, -0.01725, 0.081223, 0.011919]
      - [0, -0.01725, 0.09531, 0.010117]
      - [0, -0.01725, 0.109398, 0.011919]
  - link: r_gripper_r_finger_tip
    geometry_volume: 0.000010101
    sphere_volume: 0.000029568
    spheres:  # x y z radius
      - [-0.01365, -0.0045, -0.0274, 0.010091]
      - [-0.01365, -0.0045, -0.015, 0.010213]
      - [0, -0.0045, -0.02635, 0.01007]
      - [0.00105, -0.0045, -0.0129, 0.010213]
      - [-0.01365, -0.0045, -0.0026, 0.010091]
      - [0.00105, -0.0045, -0.00155, 0.009493]
      - [0.01365, -0.0045, -0.0274, 0.010091]
      - [0.01365, -0.0045, -0.015, 0.010213]
      - [0.0147, -0.0045, -0.0026, 0.009354]
  - link: right_gripper
    spheres: []
  - link: right_upper_forearm_visual
    geometry_volume: 0.003076248
    sphere_volume: 0.004222977
    spheres:  # x y z radius
      - [0, 0, 0.0408, 0.072574]
      - [0, 0, 0.1156, 0.068981]
      - [0, 0, 0.1836, 0.068981]
      - [0, 0, 0.2448, 0.065895]
  - link: right_upper_elbow_visual
    geometry_volume: 0.003087557
    sphere_volume: 0.004240855
    spheres:  # x y z radius
      - [0, 0, 0.04095, 0.072659]
      - [0, 0, 0.116025, 0.069043]
      - [0, 0, 0.184275, 0.069043]
      - [0, 0, 0.2457, 0.065937]
  - link: torso_collision_2
    geometry_volume: 0.004390641
    sphere_volume: 0.010592277
    spheres:  # x y z radius
      - [0.046881, -0.18998, 0.123475, 0.11645]
      - [0.071015, -0.286384, 0.123475, 0.11645]
  - link: torso_collision_3
    geometry_volume: 0.004348786
    sphere_volume: 0.010481373
    spheres:  # x y z radius
      - [0.071002, 0.285977, 0.123475, 0.116022]
      - [0.046772, 0.189821, 0.123475, 0.116022]
  - link: torso_collision_4
    geometry_volume: 0.020314302
    sphere_volume: 0.085466538
    spheres:  # x y z radius
      - [-0.139055, -0.113343, 0.046835, 0.14041]
      - [-0.171112, -0.113205, 0.196195, 0.154889]
      - [-0.148419, 0.113205, 0.071487, 0.157086]
      - [-0.167057, 0.127916, 0.27736, 0.157954]
      - [-0.154668, -0.110156, 0.37446, 0.14847]
      - [-0.138429, -0.113205, 0.534371, 0.144133]
      - [-0.14161, 0.113205, 0.501821, 0.164984]
  - link: torso_collision_5
    geometry_volume: 0.005624419
    sphere_volume: 0.025246327
    spheres:  # x y z radius
      - [-0.100083, -0.167955, 0.186245, 0.08529]
      - [-0.100083, -0.055987, 0.186393, 0.085305]
      - [0.017765, -0.156756, 0.18584, 0.089235]
      - [-0.095773, 0.056027, 0.186452, 0.088482]
      - [0.006601, -0.011214, 0.186058, 0.091976]
      - [0.135612, -0.167955, 0.185405, 0.085289]
      - [0.131303, -0.056011, 0.185642, 0.088482]
      - [0.131282, 0.05598, 0.18579, 0.088498]
      - [0.017702, 0.151991, 0.186048, 0.09289]
      - [-0.100103, 0.167994, 0.186615, 0.085274]
      - [0.135613, 0.167971, 0.185849, 0.08529]
