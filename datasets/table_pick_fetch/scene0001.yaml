name: ""
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
robot_model_name: fetch
fixed_frame_transforms:
  []
allowed_collision_matrix:
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]
  entry_values:
    - [false, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, false, true, true, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, true, false, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [false, true, false, false, true, true, true, false, false, true, true, false, true, true, true, true, false, false, true, true, true]
    - [true, true, true, true, false, true, false, true, true, false, true, true, true, true, true, true, true, true, true, false, true]
    - [false, false, false, true, true, false, true, false, false, true, true, false, true, false, true, true, false, false, true, true, true]
    - [false, false, false, true, false, true, false, false, false, true, false, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, false, true, false, false, false, true, false, true, true, false, true, true, true, true, true, false, false, false]
    - [true, true, true, false, true, false, false, true, false, false, true, true, false, true, true, true, true, true, false, false, false]
    - [false, false, false, true, false, true, true, false, false, false, true, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, false, true, true, true, true, true, true, true, true, true, true]
    - [true, true, true, false, true, false, false, true, true, false, true, false, true, true, true, true, true, true, true, false, false]
    - [false, false, false, true, true, true, true, false, false, true, true, true, false, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, false, false, true, true, false, true, true, false, false, true, true, true, true, true, false, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, false, true, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, true, false, true, true, false, true, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, false, true, false, false, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, false, false, false, false]
    - [true, true, true, true, true, true, true, false, false, true, true, true, true, true, true, false, false, false, false, true, true]
    - [false, false, false, true, false, true, true, false, false, true, true, false, true, false, true, true, false, false, true, false, true]
    - [false, false, false, true, true, true, true, false, false, true, true, false, true, true, true, false, false, false, true, true, false]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.43768197815612864, 0.585179725292895, 0.7949520020798173]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.015629149528012865, 0.781697807990841, 0.8449520020798172]
          orientation: [0, 0, -0.1666007377558248, 0.9860244389360818]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.12522200655806365, 1.6201306071977886, 0.34495200207981724]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.41393539246791256, 0.89949942616581, 0.34495200207981724]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.4864142373962452, 0.601722186815389, 0.34495200207981724]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9472568383702691, -0.1189089942165896, 0.34495200207981724]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.5362394224641663, 0.7506108064905995, 0.6949520020798172]
          orientation: [0, 0, 0.4477366543541364, 0.8941654703396708]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.8102120672839568, 1.0318256975526607, 0.8449520020798172]
          orientation: [0, 0, 0.6169354405273979, 0.7870137624090606]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.7542046237979264, 0.6014853211553872, 0.8949520020798173]
          orientation: [0, 0, 0.30766456507552303, 0.9514948845878728]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.13516772157012563, 0.5176180410329424, 0.8949520020798173]
          orientation: [0, 0, 0.3856754885923627, 0.9226344983247929]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.5167118644259382, 0.33127164718169894, 0.8949520020798173]
          orientation: [0, 0, 0.15192559026561483, 0.9883919339120714]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.46624826552480314, 0.9109848548483009, 0.8949520020798173]
          orientation: [0, 0, 0.8474507270450512, 0.5308740577866038]
