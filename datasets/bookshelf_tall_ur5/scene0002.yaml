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
        - position: [0.9068214907022389, 0.14778510984590182, 1.38]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7015316711119849, 0.2767909925020592, 1.38]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5259937551149273, -0.3421439764532246, 1.38]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9064968202766512, 0.15594708421659875, 0.7799999999999999]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7106801511803201, 0.046804969865655355, 0.7799999999999999]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5286997513036562, -0.4101707192636577, 0.7799999999999999]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9166762547196697, -0.09995636889808464, 1.08]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7191860633668146, -0.16702737146908875, 1.08]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5344405935389286, -0.5544912470902699, 1.08]
          orientation: [0, 0, 0.01987741920594014, 0.9998024245848335]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.017629387791212, -0.12192929464544763, 0.6999999999999998]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.017629387791212, -0.12192929464544763, 1]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.017629387791212, -0.12192929464544763, 1.2999999999999998]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.017629387791212, -0.12192929464544763, 1.6]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.0375028797077996, -0.621534182851159, 0.82]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9977558958746237, 0.37767559356026387, 0.82]
          orientation: [0, 0, 0.01987741920594013, 0.9998024245848334]
