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
        - position: [0.29533456657596396, 1.2170764603610134, 0.6799999999999999]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.28676192567199765, 0.9925351438932256, 0.6799999999999999]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5792820303517583, 0.5989863897733497, 0.6799999999999999]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6044891169026166, 1.0435438224759814, 0.08000000000000007]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.27379482284547724, 0.9998137544031954, 0.08000000000000007]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.227465028124735, 0.7964660399507522, 0.08000000000000007]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.45374802276571435, 1.1281568410313076, 0.3800000000000001]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8932000421924603, 0.6521332123588746, 0.3800000000000001]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3983525496138081, 0.7005445587553406, 0.3800000000000001]
          orientation: [0, 0, 0.5052350401311774, 0.8629817809337851]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7264854052725317, 1.0897422808455084, 0]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7264854052725317, 1.0897422808455084, 0.30000000000000004]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7264854052725317, 1.0897422808455084, 0.6000000000000001]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7264854052725317, 1.0897422808455084, 0.9000000000000001]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.1624940399950876, 0.845004726621861, 0.12]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.2904767705499758, 1.3344798350691558, 0.12]
          orientation: [0, 0, 0.5052350401311775, 0.8629817809337851]
