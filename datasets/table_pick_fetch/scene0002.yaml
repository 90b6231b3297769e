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
        - position: [0.13950746412123713, 0.8421525959606245, 0.8674718855765271]
          orientation: [0, 0, 0.6922385152936561, 0.7216687868711207]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.22592929138529627, 0.676770486150108, 0.917471885576527]
          orientation: [0, 0, 0.13522902807761678, 0.9908143670563034]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.6966785021244919, 1.4901905437440375, 0.41747188557652704]
          orientation: [0, 0, 0.6922385152936559, 0.7216687868711207]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.7341290104237549, 0.5909700705406484, 0.41747188557652704]
          orientation: [0, 0, 0.6922385152936559, 0.7216687868711207]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.0018490583707984, 1.4194506947343188, 0.41747188557652704]
          orientation: [0, 0, 0.6922385152936559, 0.7216687868711207]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9643985500715354, 0.5202302215309296, 0.41747188557652704]
          orientation: [0, 0, 0.6922385152936559, 0.7216687868711207]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.13386002397352176, 1.0052103826374836, 0.767471885576527]
          orientation: [0, 0, 0.6922385152936559, 0.7216687868711207]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.06924427374251918, 1.3267932160769673, 0.917471885576527]
          orientation: [0, 0, 0.956065023296186, 0.29315468822733076]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.4158966499358774, 1.050543559461073, 0.9674718855765271]
          orientation: [0, 0, 0.8024657418337616, 0.5966981927098413]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.034370152844986346, 0.6772731132044857, 0.9674718855765271]
          orientation: [0, 0, 0.13713106326004545, 0.9905529120088283]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3889838684961135, 0.6775981645235305, 0.9674718855765271]
          orientation: [0, 0, 0.9357454258743492, 0.3526761941997688]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.05573312083952642, 1.1009613368025994, 0.9674718855765271]
          orientation: [0, 0, 0.25570684081137646, 0.9667543698180348]
