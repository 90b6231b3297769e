name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [base_link, ee_link, forearm_link, fts_robotside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]
  entry_values:
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, false, true, true, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false]
    - [false, true, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, true, false, true, false, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, false, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, false, true, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, false, true, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, false, true, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, false, true, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, false, true, false, false, true, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, true, false, false, false, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false]
    - [false, false, true, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, true, true, false, true, true, true, true, true, true, true, true, true, false, false, false, true, true]
    - [false, true, false, false, true, true, true, true, true, true, true, true, true, false, false, true, false, true]
    - [false, true, false, true, true, true, true, true, true, true, true, true, true, false, false, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.1845629038763061, 0.18726042246188193, 0.44000000000000006]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9601226032282962, -0.0689019425047159, 0.44000000000000006]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.0284945555916758, 0.6041871429976582, 0.6900000000000001]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8032846315652485, 0.3500807782049448, 0.6900000000000001]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.1770273038356691, 0.20739130131556346, 0.9400000000000001]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9550485099823178, -0.055346823353456136, 0.9400000000000001]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9932553279987961, 0.6983265104991212, 1.19]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7994211214304439, 0.3604019011486127, 1.19]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.2139558022817043, 0.10873915358259367, 1.44]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9531942074620992, -0.050393171462259946, 1.44]
          orientation: [0, 0, 0.9840058906553005, 0.1781359232599338]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 0.35]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 0.6]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 0.85]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 1.1]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 1.35]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 0.9]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.0223510996813954, 0.33535218637891634, 1.6]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9166773417998921, -0.23808748516047193, 0.82]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.5661037461497014, 0.6984477005281902, 0.82]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.4785984532130896, -0.02774332777035743, 0.82]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.1280248575628986, 0.9087918579183046, 0.82]
          orientation: [0, 0, 0.9840058906553004, 0.1781359232599338]
