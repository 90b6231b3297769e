# Spheres enclosing the collision geometry of each link of robot 'panda' (link frames,
# metres): every point of a link's collision geometry lies in one of the link's spheres.
# Written by mbm robot fit-spheres; valid while the geometry's fingerprint is this one.
robot: panda
fingerprint: "76ea7ff971d06a47"
sphere_count: 36
links:
  - link: panda_link0
    geometry_volume: 0.004602781
    sphere_volume: 0.009612204
    spheres:  # x y z radius
      - [-0.042891, 0, 0.063361, 0.1319]
  - link: panda_link1
    geometry_volume: 0.004491357
    sphere_volume: 0.010217873
    spheres:  # x y z radius
      - [0.0001, -0.059176, 0.004102, 0.106904]
      - [0.0001, -0.030621, -0.088767, 0.100399]
      - [0.0001, -0.006145, -0.168369, 0.100398]
  - link: panda_link2
    geometry_volume: 0.00452048
    sphere_volume: 0.010287038
    spheres:  # x y z radius
      - [-0.0001, -0.156543, 0.009946, 0.107091]
      - [-0.0001, -0.063043, 0.038592, 0.100511]
      - [-0.0001, 0.0171, 0.063147, 0.100511]
  - link: panda_link3
    geometry_volume: 0.004815658
    sphere_volume: 0.003789916
    spheres:  # x y z radius
      - [0.07903, 0.040598, -0.003395, 0.076159]
      - [0.032732, 0.016852, -0.048301, 0.080655]
      - [0.000555, 0.000348, -0.079511, 0.070808]
  - link: panda_link4
    geometry_volume: 0.004870163
    sphere_volume: 0.003842665
    spheres:  # x y z radius
      - [-0.077069, 0.080337, 0.00288, 0.07647]
      - [-0.031859, 0.033189, 0.026023, 0.080947]
      - [-0.000377, 0.000355, 0.04214, 0.071037]
  - link: panda_link5
    geometry_volume: 0.005418412
    sphere_volume: 0.010053544
    spheres:  # x y z radius
      - [0.000679, 0.062554, -0.008432, 0.092221]
      - [0.0007, 0.045758, -0.078421, 0.100424]
      - [0.000743, 0.025588, -0.160427, 0.096715]
      - [0.0007, 0.012502, -0.233643, 0.096463]
  - link: panda_link6
    geometry_volume: 0.002101029
    sphere_volume: 0.004052403
    spheres:  # x y z radius
      - [-0.017819, -0.023606, 0.023662, 0.061808]
      - [0.0421, -0.018613, 0.0102, 0.064286]
      - [-0.017819, 0.030694, 0.023662, 0.060346]
      - [0.039559, 0.047803, 0.010832, 0.06495]
      - [0.102019, -0.018613, -0.003262, 0.064286]
      - [0.102019, 0.046262, -0.003262, 0.062909]
  - link: panda_link7
    geometry_volume: 0.000724761
    sphere_volume: 0.00130482
    spheres:  # x y z radius
      - [-0.0018, -0.0019, 0.0794, 0.059715]
      - [0.017091, 0.017172, 0.08004, 0.053347]
      - [0.039566, 0.039673, 0.079817, 0.052652]
  - link: panda_link8
    spheres: []
  - link: panda_hand
    geometry_volume: 0.001108068
    sphere_volume: 0.002319792
    spheres:  # x y z radius
      - [0, -0.078419, 0.022228, 0.057937]
      - [0, -0.027581, 0.022228, 0.058277]
      - [0, 0.024031, 0.022228, 0.058277]
      - [0, 0.074819, 0.023984, 0.057315]
  - link: panda_leftfinger
    geometry_volume: 0.000034457
    sphere_volume: 0.000077457
    spheres:  # x y z radius
      - [0, 0.014, 0.008616, 0.020252]
      - [0, 0.013076, 0.027481, 0.019987]
      - [0, 0.011334, 0.04611, 0.019793]
  - link: panda_rightfinger
    geometry_volume: 0.000034457
    sphere_volume: 0.000077457
    spheres:  # x y z radius
      - [0, -0.014, 0.008616, 0.020252]
      - [0, -0.013076, 0.027481, 0.019987]
      - [0, -0.011334, 0.04611, 0.019793]
