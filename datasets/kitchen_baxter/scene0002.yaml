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
    - id: cupboard
      primitives:
        - type: box
          dimensions: [0.721, 1.694, 0.05]
        - type: box
          dimensions: [0.129, 1.694, 0.676]
        - type: box
          dimensions: [0.592, 0.116, 0.676]
        - type: box
          dimensions: [0.592, 0.117, 0.676]
        - type: box
          dimensions: [0.592, 1.461, 0.051]
        - type: box
          dimensions: [0.55, 1.461, 0.062]
      primitive_poses:
        - position: [1.2197822487027565, -0.297787270810383, 0.6460000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.5157822487027566, -0.297787270810383, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.1552822487027568, -1.086787270810383, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.1552822487027568, 0.490712729189617, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.1552822487027568, -0.298287270810383, 1.3215000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.1762822487027567, -0.298287270810383, 0.9750000000000001]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.5653496202636407, 0.859254682520405, 0.9839]
          orientation: [-0, -0, -0.9294127482027583, 0.3690419264503644]
        - position: [0.3412294670244705, 1.1326915068730348, 0.9848999999999999]
          orientation: [0.657195263778569, 0.2609525279999583, -0.6571928497700056, 0.2609515694695611]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.5036422049005153, -1.384731847829875, 0.9839]
          orientation: [0, 0, 0.885449504584515, 0.4647355966902437]
        - position: [0.2520902678663994, -1.6020976063439154, 0.9848999999999999]
          orientation: [-0.6261084989992787, 0.32861829541798504, 0.6261061991785686, 0.3286170883378021]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [0.39278715451015517, -0.726297270810383, -0.44601736561626465]
          orientation: [0, -0.4780531820344538, 0, 0.8783308916044872]
    - id: kitchen_counter
      primitives:
        - type: box
          dimensions: [0.829, 0.829, 0.071]
        - type: box
          dimensions: [0.241, 0.829, 0.805]
        - type: box
          dimensions: [0.588, 0.829, 0.136]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.579, 0.695, 0.056]
        - type: box
          dimensions: [0.818, 1.638, 0.677]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.392, 0.218, 0.196]
        - type: box
          dimensions: [0.392, 0.869, 0.196]
      primitive_poses:
        - position: [1.1687822487027566, -0.726287270810383, -0.6595]
          orientation: [0, 0, 0, 1]
        - position: [1.4627822487027566, -0.726287270810383, -0.22149999999999997]
          orientation: [0, 0, 0, 1]
        - position: [1.0482822487027565, -0.726287270810383, 0.11299999999999999]
          orientation: [0, 0, 0, 1]
        - position: [1.0482822487027565, -1.107287270810383, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [1.0482822487027565, -0.34528727081038296, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [1.0527822487027567, -0.726287270810383, -0.23699999999999993]
          orientation: [0, 0, 0, 1]
        - position: [1.1712822487027568, 0.501212729189617, -0.35649999999999993]
          orientation: [0, 0, 0, 1]
        - position: [0.8687822487027566, 0.501212729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.4737822487027565, 0.501212729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.1712822487027568, -0.20878727081038298, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.1712822487027568, 0.885712729189617, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
