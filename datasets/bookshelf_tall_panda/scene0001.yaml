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
        - position: [0.8985815365778982, -0.7415072166514983, 0.6799999999999999]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4254435258619236, -0.8877955142670837, 0.6799999999999999]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.48669958572694183, -0.5695447929554113, 0.6799999999999999]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.649918773366142, -0.9576652214372623, 0.08000000000000007]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6377463301368312, -0.7032445586283949, 0.08000000000000007]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7097596616399746, -0.37564273727986053, 0.08000000000000007]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8568062896872316, -0.7778216768492617, 0.3800000000000001]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3108733719444719, -0.9873892594620756, 0.3800000000000001]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5040308514054166, -0.5544790398000792, 0.3800000000000001]
          orientation: [0, 0, -0.4146945323156126, 0.9099606831438024]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8304566272358292, -0.9332279306854376, 0]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8304566272358292, -0.9332279306854376, 0.30000000000000004]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8304566272358292, -0.9332279306854376, 0.6000000000000001]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8304566272358292, -0.9332279306854376, 0.9000000000000001]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.45310090731391495, -1.261256375552973, 0.12]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.2078123471577435, -0.6051994858179022, 0.12]
          orientation: [0, 0, -0.41469453231561243, 0.9099606831438024]
