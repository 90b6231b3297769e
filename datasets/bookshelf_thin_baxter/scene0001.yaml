name: ""
robot_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.00076699, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
robot_model_name: baxter
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [head, l_gripper_l_finger, l_gripper_l_finger_2, l_gripper_l_finger_tip, l_gripper_r_finger, l_gripper_r_finger_2, l_gripper_r_finger_tip, left_gripper_base, left_hand, left_lower_elbow, left_lower_forearm, left_lower_shoulder, left_upper_elbow, left_upper_elbow_visual, left_upper_forearm, left_upper_forearm_visual, left_upper_shoulder, left_wrist, pedestal, pedestal_2, r_gripper_l_finger, r_gripper_l_finger_2, r_gripper_l_finger_tip, r_gripper_r_finger, r_gripper_r_finger_2, r_gripper_r_finger_tip, right_gripper_base, right_hand, right_lower_elbow, right_lower_forearm, right_lower_shoulder, right_upper_elbow, right_upper_elbow_visual, right_upper_forearm, right_upper_forearm_visual, right_upper_shoulder, right_wrist, torso, torso_collision_2, torso_collision_3, torso_collision_4, torso_collision_5]
  entry_values:
    - [false, true, true, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, true, false, true, true, true, false, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, false, true, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, false, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, false, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, false, true, true, false, false, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, false, true, true, true, true, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, true, false, true, true, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, true, true, true, false, true, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, true, true, false, true, true, false, false, true, true, true, true, true, false, true, true, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, true, true, true, true, false, true, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false, false, false]
    - [false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, false, true, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, false, true, true, true, true, true]
    - [false, true, true, false, true, true, false, true, true, true, true, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, false, true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, false, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, true, true, false, true, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, true, true, true, false, true, true, true, true, false, false, false, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, true, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, false, true, true, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, false, true, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, false, true, true, false, false, true, true, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, false, true, true, true, true, true, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, false, false, false, false, false, false, false, false, true, true, false, true, true, true, true, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, true, false, false, true, false, true, true, false, false, false, false, false, false, false, false, true, true, true, false, true, true, true, true, false, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, true, true, false, true, true, true, true, true, true, false, true, true, true, false, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, true, true, false, true, true, false, true, true, true, true, true, true, true, false, true, false, true, false, false, false, false, false]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, true, false, true, true, true, true, false, true, false, true, true, false, false, false, false, false, false, false, false, true, false, true, true, true, false, false, false, false, true, true, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true, false, true, true, true, true, false, false, false, true, true, false, false, false, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, false, true, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, false, true, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, true, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, true, false, true]
    - [true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, false, true, true, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.032451449427561875, 1.2470425676850005, -0.25999999999999995]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.13333900932594742, 0.9073466337889724, -0.25999999999999995]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5346790273896805, 1.1066695386989294, -0.010000000000000009]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4497474258279833, 0.8189102161766619, -0.010000000000000009]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.19595634229165773, 1.201342813086683, 0.24]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.12677930985090713, 0.9091800752903054, 0.24]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5180985249266706, 1.111303803034408, 0.49]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.612863983102504, 0.7733190017011169, 0.49]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1673075398468429, 1.2093501773822086, 0.74]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1511790292513182, 0.9868696640421598, 0.74]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, -0.35]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, -0.09999999999999998]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, 0.15000000000000002]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, 0.40000000000000013]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, 0.6500000000000001]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, 0.20000000000000007]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2966519890142253, 1.0693657033140127, 0.9000000000000001]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2656476122524938, 0.9150311368187234, 0.12]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6974411247532305, 0.6458470276058672, 0.12]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.10413714672478006, 1.4928843790221582, 0.12]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8589515902809443, 1.223700269809302, 0.12]
          orientation: [0, 0, 0.6044898224069383, 0.796612863696305]
