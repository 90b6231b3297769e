# Spheres enclosing the collision geometry of each link of robot 'shadowhand' (link frames,
# metres): every point of a link's collision geometry lies in one of the link's spheres.
# Written by mbm robot fit-spheres; valid while the geometry's fingerprint is this one.
robot: shadowhand
fingerprint: "f5b20bc4dd46d174"
sphere_count: 96
links:
  - link: calib_kuka_arm_base_link
    geometry_volume: 0.001992757
    sphere_volume: 0.003722559
    spheres:  # x y z radius
      - [0, 0, 0.050661, 0.096143]
  - link: kuka_arm_1_link
    geometry_volume: 0.004242283
    sphere_volume: 0.005809063
    spheres:  # x y z radius
      - [0, 0.053859, 0.2, 0.088571]
      - [-0.000031, 0.028544, 0.102281, 0.080686]
      - [-0.000009, 0.044847, 0.147297, 0.076883]
      - [0.000023, 0.004134, 0.053435, 0.082419]
  - link: kuka_arm_2_link
    geometry_volume: 0.004211378
    sphere_volume: 0.0058699
    spheres:  # x y z radius
      - [-0.000246, -0.060504, 0.0002, 0.083966]
      - [0.000011, -0.040279, 0.075538, 0.087589]
      - [-0.001676, -0.014491, 0.125776, 0.07825]
      - [0.00017, -0.000183, 0.183388, 0.070585]
  - link: kuka_arm_3_link
    geometry_volume: 0.00432343
    sphere_volume: 0.006114264
    spheres:  # x y z radius
      - [0, -0.053859, 0.171051, 0.091493]
      - [0, -0.053859, 0.2, 0.088571]
      - [0.000141, -0.003408, 0.047275, 0.078517]
      - [0, -0.031323, 0.107025, 0.084525]
  - link: kuka_arm_4_link
    geometry_volume: 0.004325689
    sphere_volume: 0.006042181
    spheres:  # x y z radius
      - [0, 0.062349, 0, 0.082748]
      - [0, 0.055595, 0.050245, 0.088612]
      - [0, 0.025352, 0.11033, 0.083099]
      - [-0.000084, 0.00148, 0.17061, 0.077179]
  - link: kuka_arm_5_link
    geometry_volume: 0.002311899
    sphere_volume: 0.004338376
    spheres:  # x y z radius
      - [0.000005, 0.030843, 0.116934, 0.079965]
      - [-0.000022, 0.065672, 0.182395, 0.073084]
      - [0.000007, 0.002086, 0.050388, 0.076739]
  - link: kuka_arm_6_link
    geometry_volume: 0.001860733
    sphere_volume: 0.002823806
    spheres:  # x y z radius
      - [0.000054, -0.001726, 0.001415, 0.087683]
  - link: kuka_arm_7_link
    geometry_volume: 0.000151405
    sphere_volume: 0.000290156
    spheres:  # x y z radius
      - [0, -0.000015, -0.018747, 0.041069]
  - link: wrist
    geometry_volume: 0.000008
    sphere_volume: 0.000021771
    spheres:  # x y z radius
      - [0, 0, 0, 0.017322]
  - link: palm
    geometry_volume: 0.00007
    sphere_volume: 0.000152182
    spheres:  # x y z radius
      - [-0.006625, 0, 0.01225, 0.020713]
      - [0.018375, 0, 0.014, 0.020765]
      - [-0.006625, 0, 0.035, 0.019728]
      - [0.016625, 0, 0.0385, 0.019728]
      - [-0.008375, 0, 0.05775, 0.019628]
      - [0.016625, 0, 0.0595, 0.019728]
  - link: ffknuckle
    geometry_volume: 0.000000125
    sphere_volume: 0.000000341
    spheres:  # x y z radius
      - [0, 0, 0, 0.004332]
  - link: ffproximal
    geometry_volume: 0.00000256
    sphere_volume: 0.000005193
    spheres:  # x y z radius
      - [0, 0, 0.008, 0.006405]
      - [0, 0, 0.015, 0.00693]
      - [0, 0, 0.021, 0.006002]
      - [0, 0, 0.026, 0.006405]
      - [0, 0, 0.032, 0.006405]
      - [0, 0, 0.037, 0.006002]
      - [0, 0, 0.042, 0.006405]
  - link: ffmiddle
    geometry_volume: 0.00000096
    sphere_volume: 0.000002136
    spheres:  # x y z radius
      - [0, 0, 0.00725, 0.006089]
      - [0, 0, 0.012125, 0.006238]
      - [0, 0, 0.017375, 0.006238]
  - link: ffdistal
    geometry_volume: 0.000009612
    sphere_volume: 0.000018731
    spheres:  # x y z radius
      - [0, -0.000373, 0.013494, 0.013948]
      - [0, -0.000373, 0.026483, 0.013948]
  - link: fftip
    spheres: []
  - link: KTHbase
    geometry_volume: 0.000000001
    sphere_volume: 0.000000003
    spheres:  # x y z radius
      - [0, 0, 0, 0.000868]
  - link: thproximal
    geometry_volume: 0.00000128
    sphere_volume: 0.000002858
    spheres:  # x y z radius
      - [0, 0, 0.013, 0.00693]
      - [0, 0, 0.02, 0.006405]
      - [0, 0, 0.026, 0.006405]
  - link: thhub
    geometry_volume: 0.000000001
    sphere_volume: 0.000000003
    spheres:  # x y z radius
      - [0, 0, 0, 0.000868]
  - link: thmiddle
    geometry_volume: 0.00000096
    sphere_volume: 0.000002136
    spheres:  # x y z radius
      - [0, 0, 0.01075, 0.006089]
      - [0, 0, 0.015625, 0.006238]
      - [0, 0, 0.020875, 0.006238]
  - link: thdistal
    geometry_volume: 0.000009096
    sphere_volume: 0.000013681
    spheres:  # x y z radius
      - [-0.000004, 0.002047, 0.015994, 0.012399]
      - [-0.000004, 0.002047, 0.028984, 0.012399]
  - link: thtip
    spheres: []
  - link: lfmetacarpal
    geometry_volume: 0.00000192
    sphere_volume: 0.000004015
    spheres:  # x y z radius
      - [0, 0, 0.02725, 0.006089]
      - [0, 0, 0.0325, 0.006405]
      - [0, 0, 0.0385, 0.006405]
      - [0, 0, 0.0445, 0.006405]
      - [0, 0, 0.05125, 0.006788]
  - link: lfknuckle
    geometry_volume: 0.000000125
    sphere_volume: 0.000000341
    spheres:  # x y z radius
      - [0, 0, 0, 0.004332]
  - link: lfproximal
    geometry_volume: 0.00000256
    sphere_volume: 0.000005193
    spheres:  # x y z radius
      - [0, 0, 0.008, 0.006405]
      - [0, 0, 0.015, 0.00693]
      - [0, 0, 0.021, 0.006002]
      - [0, 0, 0.026, 0.006405]
      - [0, 0, 0.032, 0.006405]
      - [0, 0, 0.037, 0.006002]
      - [0, 0, 0.042, 0.006405]
  - link: lfmiddle
    geometry_volume: 0.00000096
    sphere_volume: 0.000002136
    spheres:  # x y z radius
      - [0, 0, 0.00725, 0.006089]
      - [0, 0, 0.012125, 0.006238]
      - [0, 0, 0.017375, 0.006238]
  - link: lfdistal
    geometry_volume: 0.000009473
    sphere_volume: 0.000014921
    spheres:  # x y z radius
      - [0, 0.000317, 0.009601, 0.012806]
      - [0, 0.001666, 0.023016, 0.012692]
  - link: lftip
    spheres: []
  - link: mfknuckle
    geometry_volume: 0.000000125
    sphere_volume: 0.000000341
    spheres:  # x y z radius
      - [0, 0, 0, 0.004332]
  - link: mfproximal
    geometry_volume: 0.00000256
    sphere_volume: 0.000005193
    spheres:  # x y z radius
      - [0, 0, 0.008, 0.006405]
      - [0, 0, 0.015, 0.00693]
      - [0, 0, 0.021, 0.006002]
      - [0, 0, 0.026, 0.006405]
      - [0, 0, 0.032, 0.006405]
      - [0, 0, 0.037, 0.006002]
      - [0, 0, 0.042, 0.006405]
  - link: mfmiddle
    geometry_volume: 0.00000096
    sphere_volume: 0.000002136
    spheres:  # x y z radius
      - [0, 0, 0.00725, 0.006089]
      - [0, 0, 0.012125, 0.006238]
      - [0, 0, 0.017375, 0.006238]
  - link: mfdistal
    geometry_volume: 0.000009473
    sphere_volume: 0.000014921
    spheres:  # x y z radius
      - [0, 0.000317, 0.009601, 0.012806]
      - [0, 0.001666, 0.023016, 0.012692]
  - link: mftip
    spheres: []
  - link: rfknuckle
    geometry_volume: 0.000000125
    sphere_volume: 0.000000341
    spheres:  # x y z radius
      - [0, 0, 0, 0.004332]
  - link: rfproximal
    geometry_volume: 0.00000256
    sphere_volume: 0.000005193
    spheres:  # x y z radius
      - [0, 0, 0.008, 0.006405]
      - [0, 0, 0.015, 0.00693]
      - [0, 0, 0.021, 0.006002]
      - [0, 0, 0.026, 0.006405]
      - [0, 0, 0.032, 0.006405]
      - [0, 0, 0.037, 0.006002]
      - [0, 0, 0.042, 0.006405]
  - link: rfmiddle
    geometry_volume: 0.00000096
    sphere_volume: 0.000002136
    spheres:  # x y z radius
      - [0, 0, 0.00725, 0.006089]
      - [0, 0, 0.012125, 0.006238]
      - [0, 0, 0.017375, 0.006238]
  - link: rfdistal
    geometry_volume: 0.000009612
    sphere_volume: 0.000018731
    spheres:  # x y z radius
      - [0, -0.000373, 0.013494, 0.013948]
      - [0, -0.000373, 0.026483, 0.013948]
  - link: rftip
    spheres: []
