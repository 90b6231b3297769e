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
        - position: [0.8925836489204712, 0.2091188234044059, 0.36974758361797744]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.7904427724512326, 0.554524202587538, 0.41974758361797737]
          orientation: [0, 0, -0.09657133047272042, 0.9953260662369537]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.519360528059969, 1.0687570349440108, -0.08025241638202266]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.620674556965458, 1.0201409331060751, -0.08025241638202266]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.611190942642736, -0.6287609104567314, -0.08025241638202266]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7125049715482253, -0.6773770122946671, -0.08025241638202266]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.115932749804097, 0.19569001132467184, 0.26974758361797735]
          orientation: [0, 0, 0.02701880934840103, 0.9996349253309404]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.4318138522795423, 0.1347958460994756, 0.41974758361797737]
          orientation: [0, 0, 0.4773551337992339, 0.8787104621179354]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.1672294708239688, -0.07033125104578009, 0.4697475836179774]
          orientation: [0, 0, 0.7248593101179138, 0.6888969302699659]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.7583148525753994, 0.42353795281968926, 0.4697475836179774]
          orientation: [0, 0, 0.47303436068700516, 0.8810439793843644]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.7888846640060407, -0.03532360505347876, 0.4697475836179774]
          orientation: [0, 0, 0.4083273627255481, 0.9128355628751537]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.0733552289787005, 0.31768983816079555, 0.4697475836179774]
          orientation: [0, 0, -0.47381570297206216, 0.8806240285258463]
