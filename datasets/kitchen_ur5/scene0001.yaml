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
        - position: [0.8189156858656517, -0.3138138894258282, 1.4460000000000002]
          orientation: [0, 0, 0, 1]
        - position: [1.1149156858656515, -0.3138138894258282, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7544156858656517, -1.1028138894258281, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7544156858656517, 0.47468611057417176, 1.8090000000000002]
          orientation: [0, 0, 0, 1]
        - position: [0.7544156858656517, -0.3143138894258282, 2.1215]
          orientation: [0, 0, 0, 1]
        - position: [0.7754156858656517, -0.3143138894258282, 1.7750000000000001]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.06827180738956491, 0.3580192479779592, 1.7839]
          orientation: [0, 0, -0.5367818936373113, 0.8437210431553442]
        - position: [-0.26158114138546196, 0.2307613516240608, 1.7849]
          orientation: [0.3795628141132115, 0.5966019667626078, -0.3795614199037061, 0.5965997753252432]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.10789789936135548, -1.4081241719022106, 1.7839]
          orientation: [0, 0, 0.8903394750080755, 0.45529728666262054]
        - position: [-0.13897639150994034, -1.6307883461799664, 1.7849]
          orientation: [-0.6295662365960522, 0.32194439013723397, 0.6295639240743862, 0.321943207571629]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [0.012979513982652305, -0.7423238894258283, 0.38398083236897385]
          orientation: [0, -0.4388013083367493, 0, 0.8985841150398537]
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
        - position: [0.7679156858656516, -0.7423138894258283, 0.1405]
          orientation: [0, 0, 0, 1]
        - position: [1.0619156858656515, -0.7423138894258283, 0.5785]
          orientation: [0, 0, 0, 1]
        - position: [0.6474156858656517, -0.7423138894258283, 0.9129999999999999]
          orientation: [0, 0, 0, 1]
        - position: [0.6474156858656517, -1.123313889425828, 0.5105]
          orientation: [0, 0, 0, 1]
        - position: [0.6474156858656517, -0.3613138894258282, 0.5105]
          orientation: [0, 0, 0, 1]
        - position: [0.6519156858656516, -0.7423138894258283, 0.5630000000000001]
          orientation: [0, 0, 0, 1]
        - position: [0.7704156858656517, 0.48518611057417177, 0.4435]
          orientation: [0, 0, 0, 1]
        - position: [0.46791568586565163, 0.48518611057417177, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [1.0729156858656514, 0.48518611057417177, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [0.7704156858656517, -0.22481388942582825, 0.88]
          orientation: [0, 0, 0, 1]
        - position: [0.7704156858656517, 0.8696861105741717, 0.88]
          orientation: [0, 0, 0, 1]
