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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [-0.767660206535553, 0.4408715452960388, 0.9593520020798172]
          orientation: [0, 0, 0.9487423274772879, 0.3160506226112817]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.9645392106831187, -0.012282946059180566, 1.0093520020798172]
          orientation: [0, 0, 0.5790954951022416, 0.8152597178521026]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.8028595805118879, 0.12923583180064155, 0.5093520020798172]
          orientation: [0, 0, 0.9487423274772878, 0.3160506226112817]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.0826579734072495, -0.41049525413373034, 0.5093520020798172]
          orientation: [0, 0, 0.9487423274772878, 0.3160506226112817]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.7833675293025186, 1.489616645220514, 0.5093520020798172]
          orientation: [0, 0, 0.9487423274772878, 0.3160506226112817]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.06316592219788016, 0.9498855592861419, 0.5093520020798172]
          orientation: [0, 0, 0.9487423274772878, 0.3160506226112817]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.9330127513548839, 0.5395606955433917, 0.8593520020798171]
          orientation: [0, 0, 0.9487423274772878, 0.3160506226112817]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [-1.2140093815175756, 0.8137571924243869, 1.0093520020798172]
          orientation: [0, 0, 0.9926940386097798, 0.1206587987202143]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-0.7837137417907833, 0.757407075160102, 1.0593520020798173]
          orientation: [0, 0, 0.890178848292506, 0.45561125760084964]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.7003394438801567, 0.1383035834538779, 1.0593520020798173]
          orientation: [0, 0, 0.924963612708046, 0.3800556737717257]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.5136892753211424, 0.5196992127233167, 1.0593520020798173]
          orientation: [0, 0, 0.8060906880306815, 0.5917920265348486]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-1.093442484690866, 0.4696972709344118, 1.0593520020798173]
          orientation: [-0, -0, -0.9747118550480406, 0.22346543273805874]
