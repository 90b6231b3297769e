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
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.933240161803105, 0.19782360793708312, -0.25999999999999995]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6275086955793838, 0.13755126091388956, -0.25999999999999995]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8778974738896993, -0.49901275806958023, -0.010000000000000009]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5993718312969024, -0.21672842799651584, -0.010000000000000009]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9158158947039466, -0.021570559991754695, 0.24]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.628864352185749, 0.15462073944392712, 0.24]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.886059565107535, -0.39624142191491174, 0.49]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5751207728892836, -0.52208077082132, 0.49]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.920820410083093, 0.041442792664434, 0.74]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6205703428028728, 0.05018838214621347, 0.74]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, -0.35]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, -0.09999999999999998]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, 0.15000000000000002]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, 0.40000000000000013]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, 0.6500000000000001]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, 0.20000000000000007]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8043974285237012, -0.16137913516999572, 0.9000000000000001]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5449244178770618, 0.3608025925321223, 0.12]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4657537914437802, -0.6360584870121447, 0.12]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.143041065603622, 0.31330021667215335, 0.12]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.0638704391703404, -0.6835608628721138, 0.12]
          orientation: [0, 0, -0.03961641361691407, 0.9992149617435347]
