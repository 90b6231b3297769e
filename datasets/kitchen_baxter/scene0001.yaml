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
        - position: [1.3528765208368168, -0.36130261579665357, 0.6460000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.6488765208368168, -0.36130261579665357, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.288376520836817, -1.1503026157966536, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.288376520836817, 0.4271973842033464, 1.0090000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.288376520836817, -0.36180261579665357, 1.3215000000000001]
          orientation: [0, 0, 0, 1]
        - position: [1.3093765208368169, -0.36180261579665357, 0.9750000000000001]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.590530690131768, 0.6346052445748156, 0.9839]
          orientation: [0, 0, -0.8197509541339597, 0.5727201526020038]
        - position: [0.26778152114771825, 0.7789330448078459, 0.9848999999999999]
          orientation: [0.5796525231406359, 0.4049750474032276, -0.5796503939619401, 0.40497355984954875]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.6752675713845252, -1.4968274256837613, 0.9839]
          orientation: [0, 0, 0.9171983991027085, 0.3984307928403985]
        - position: [0.4582818840093239, -1.7487072809209585, 0.9848999999999999]
          orientation: [-0.6485583988396995, 0.2817336328822619, 0.6485560165560543, 0.28173259801874445]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [0.48620880697440216, -0.7898126157966535, -0.5260850584082319]
          orientation: [0, -0.5698337587613123, 0, 0.821759993779178]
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
        - position: [1.3018765208368168, -0.7898026157966536, -0.6595]
          orientation: [0, 0, 0, 1]
        - position: [1.5958765208368169, -0.7898026157966536, -0.22149999999999997]
          orientation: [0, 0, 0, 1]
        - position: [1.1813765208368168, -0.7898026157966536, 0.11299999999999999]
          orientation: [0, 0, 0, 1]
        - position: [1.1813765208368168, -1.1708026157966536, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [1.1813765208368168, -0.40880261579665356, -0.2895]
          orientation: [0, 0, 0, 1]
        - position: [1.185876520836817, -0.7898026157966536, -0.23699999999999993]
          orientation: [0, 0, 0, 1]
        - position: [1.304376520836817, 0.4376973842033464, -0.35649999999999993]
          orientation: [0, 0, 0, 1]
        - position: [1.001876520836817, 0.4376973842033464, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.6068765208368168, 0.4376973842033464, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.304376520836817, -0.27230261579665355, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
        - position: [1.304376520836817, 0.8221973842033464, 0.08000000000000007]
          orientation: [0, 0, 0, 1]
