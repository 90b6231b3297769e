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
        - position: [0.7456527158851974, 0.34253778178292776, 0.8826911182357902]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.5723493612260558, 0.6859226872888812, 0.93269111823579]
          orientation: [0, 0, -0.5088133136272307, 0.8608768854346581]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.036903913226291, 1.3878176728173495, 0.43269111823579004]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.21162773871737592, 1.0287644235799545, 0.43269111823579004]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.715115606230259, -0.17103732347726763, 0.43269111823579004]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.8898394317213443, -0.5300905727146626, 0.43269111823579004]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.9633716724738176, 0.42886355005134347, 0.7826911182357901]
          orientation: [0, 0, 0.20374797271123, 0.9790233723543397]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.2780107253760296, 0.5016869501657031, 0.93269111823579]
          orientation: [0, 0, -0.2985465519792264, 0.9543950734896502]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.091951823295172, 0.1935036062992218, 0.98269111823579]
          orientation: [0, 0, -0.13877772264069824, 0.9903235550559532]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.5851556841643586, 0.4949404290053554, 0.98269111823579]
          orientation: [0, 0, -0.01223736171730024, 0.9999251206856441]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.7579225598675299, 0.08243228251408391, 0.98269111823579]
          orientation: [0, 0, 0.2190955207876224, 0.9757034143482335]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.8838196153200334, 0.532978116343605, 0.98269111823579]
          orientation: [0, 0, 0.09253269862128077, 0.9957096462753906]
