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
        - position: [0.6589461101590847, -0.6824365370843921, -0.25999999999999995]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5230157867921222, -0.4144833095052845, -0.25999999999999995]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.14032602860236054, -0.9826814622148855, -0.010000000000000009]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1861538953830587, -0.6095028950597796, -0.010000000000000009]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8149294228837934, -0.5921330573000017, 0.24]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6189272189255505, -0.3589572668699495, 0.24]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.23150787340058804, -0.9298935214114213, 0.49]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.086842619958234, -0.6669972102915337, 0.49]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.699866537119361, -0.6587464584200314, 0.74]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.642817197863922, -0.34512663208968813, 0.74]
          orientation: [0, 0, -0.49948710478849256, 0.8663213215372281]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, -0.35]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, -0.09999999999999998]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, 0.15000000000000002]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, 0.40000000000000013]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, 0.6500000000000001]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, 0.20000000000000007]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.45251215267112727, -0.6863982874083454, 0.9000000000000001]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7349209020922923, -0.1762558580316335, 0.12]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.13051175533004927, -0.6772811223316523, 0.12]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.0355360606723036, -0.6955154524850384, 0.12]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.17010340324996198, -1.1965407167850575, 0.12]
          orientation: [0, 0, -0.4994871047884925, 0.8663213215372282]
