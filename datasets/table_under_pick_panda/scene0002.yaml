name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.4085253492618506, 0.7675594855359593, 0.24742529300766125]
          orientation: [0, 0, 0.493900469518494, 0.8695184450081614]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.10824045843479357, 0.8008936396599144, 0.2974252930076612]
          orientation: [0, 0, 0.06196262186838946, 0.9980784706079953]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.06864394203623167, 1.778119065184026, -0.20257470699233882]
          orientation: [0, 0, 0.49390046951849403, 0.8695184450081613]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.39226824514070835, 1.0050990423438866, -0.20257470699233882]
          orientation: [0, 0, 0.49390046951849403, 0.8695184450081613]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5287928740676058, 0.9075071560720285, -0.20257470699233882]
          orientation: [0, 0, 0.49390046951849403, 0.8695184450081613]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.0678806868906658, 0.13448713323188904, -0.20257470699233882]
          orientation: [0, 0, 0.49390046951849403, 0.8695184450081613]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5682623144634488, 0.9563030992079578, 0.14742529300766116]
          orientation: [0, 0, 0.49390046951849403, 0.8695184450081613]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.8047635533690495, 1.1840935142275257, 0.2974252930076612]
          orientation: [0, 0, 0.047851093988514615, 0.9988544802943531]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.8074782614243349, 0.8052350410971564, 0.34742529300766123]
          orientation: [0, 0, 0.860424668729902, 0.5095776579099965]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.16754767247342162, 0.6677800750885952, 0.34742529300766123]
          orientation: [0, 0, -0.20899717582685937, 0.9779162441111185]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6437064928078428, 0.5050525955983552, 0.34742529300766123]
          orientation: [0, 0, -0.03887960226644343, 0.9992439024220279]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.46923658362570975, 1.0034536842737334, 0.34742529300766123]
          orientation: [0, 0, 0.11154174520529511, 0.9937597491730871]
