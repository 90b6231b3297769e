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
        - position: [0.4255685943911127, 0.7921740216270814, 0.20253232208991823]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.014962680339147938, 0.9483292132363439, 0.25253232208991816]
          orientation: [0, 0, 0.27483451867403674, 0.9614915430440409]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.06196231762510497, 1.7891102520195201, -0.24746767791008184]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4574255306915351, 1.0541025901404, -0.24746767791008184]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.4503101233967763, 0.8080443163103113, -0.24746767791008184]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9309222750801364, 0.07303665443119116, -0.24746767791008184]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.4964422963526207, 0.9310734532253557, 0.10253232208991814]
          orientation: [0, 0, 0.4598382274013813, 0.8880027053001334]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.6729334322893469, 1.2504544020036708, 0.25253232208991816]
          orientation: [0, 0, 0.009289693167108605, 0.9999568498694635]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.6691328762531455, 0.8161089921082999, 0.3025323220899182]
          orientation: [0, 0, -0.24029371431651766, 0.9707002270835069]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.11284188529635475, 0.8127839162842498, 0.3025323220899182]
          orientation: [0, 0, 0.9237294094993492, 0.3830456604975226]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4173463163010107, 0.3844040413218987, 0.3025323220899182]
          orientation: [0, 0, 0.40328965731295935, 0.9150723754460058]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.381041688621908, 1.077339764829435, 0.3025323220899182]
          orientation: [0, 0, 0.5881812479703615, 0.8087291385476525]
