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
        - position: [0.41751822459990606, 0.7251562341882232, 0.2949520020798173]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.03579290308423544, 0.9216743168861693, 0.34495200207981724]
          orientation: [0, 0, -0.1666007377558248, 0.9860244389360818]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.10505825300184117, 1.7601071160931168, -0.15504799792018278]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.43409914602413513, 1.0394759350611382, -0.15504799792018278]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.466250483840023, 0.7416986957107174, -0.15504799792018278]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9270930848140466, 0.021067514678738714, -0.15504799792018278]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5160756689079439, 0.8905873153859278, 0.1949520020798172]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.7900483137277342, 1.171802206447989, 0.34495200207981724]
          orientation: [0, 0, 0.6169354405273979, 0.7870137624090606]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.7340408702417043, 0.7414618300507156, 0.3949520020798173]
          orientation: [0, 0, 0.30766456507552303, 0.9514948845878728]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.11500396801390318, 0.6575945499282704, 0.3949520020798173]
          orientation: [0, 0, 0.3856754885923627, 0.9226344983247929]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.49654811086971573, 0.4712481560770272, 0.3949520020798173]
          orientation: [0, 0, 0.15192559026561483, 0.9883919339120714]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4460845119685809, 1.0509613637436295, 0.3949520020798173]
          orientation: [0, 0, 0.8474507270450512, 0.5308740577866038]
