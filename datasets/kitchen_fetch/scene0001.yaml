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
    - id: cupboard
      primitives:
        - type: box
          dimensions: [0.721, 1.694, 0.05]
        - type: box
          dimensions: [0.129, 1.694, 0.676]
        - type: box
          dimensions: [0.592, 0.116, 0.676]
        - type: box
          dimensions: [0.592, 0.117, 0.676]
        - type: box
          dimensions: [0.592, 1.461, 0.051]
        - type: box
          dimensions: [0.55, 1.461, 0.062]
      primitive_poses:
        - position: [0.852876520836817, -0.36130261579665357, 1.346]
          orientation: [0, 0, 0, 1]
        - position: [1.1488765208368168, -0.36130261579665357, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.788376520836817, -1.1503026157966536, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.788376520836817, 0.4271973842033464, 1.709]
          orientation: [0, 0, 0, 1]
        - position: [0.788376520836817, -0.36180261579665357, 2.0215]
          orientation: [0, 0, 0, 1]
        - position: [0.809376520836817, -0.36180261579665357, 1.675]
          orientation: [0, 0, 0, 1]
    - id: cupboard_door_l
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.033, 0.039]
      primitive_poses:
        - position: [0.09053069013176793, 0.6346052445748156, 1.6839]
          orientation: [0, 0, -0.8197509541339597, 0.5727201526020038]
        - position: [-0.23221847885228172, 0.7789330448078459, 1.6848999999999998]
          orientation: [0.5796525231406359, 0.4049750474032276, -0.5796503939619401, 0.40497355984954875]
    - id: cupboard_door_r
      primitives:
        - type: box
          dimensions: [0.05, 0.846, 0.726]
        - type: cylinder
          dimensions: [0.032, 0.039]
      primitive_poses:
        - position: [0.17526757138452517, -1.4968274256837613, 1.6839]
          orientation: [0, 0, 0.9171983991027085, 0.3984307928403985]
        - position: [-0.04171811599067607, -1.7487072809209585, 1.6848999999999998]
          orientation: [-0.6485583988396995, 0.2817336328822619, 0.6485560165560543, 0.28173259801874445]
    - id: dishwasher_door
      primitives:
        - type: box
          dimensions: [0.049, 0.828, 0.832]
      primitive_poses:
        - position: [-0.013791193025597864, -0.7898126157966535, 0.17391494159176796]
          orientation: [0, -0.5698337587613123, 0, 0.821759993779178]
    - id: kitchen_counter
      primitives:
        - type: box
          dimensions: [0.829, 0.829, 0.071]
        - type: box
          dimensions: [0.241, 0.829, 0.805]
        - type: box
          dimensions: [0.588, 0.829, 0.136]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.588, 0.067, 0.669]
        - type: box
          dimensions: [0.579, 0.695, 0.056]
        - type: box
          dimensions: [0.818, 1.638, 0.677]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.213, 1.638, 0.196]
        - type: box
          dimensions: [0.392, 0.218, 0.196]
        - type: box
          dimensions: [0.392, 0.869, 0.196]
      primitive_poses:
        - position: [0.8018765208368169, -0.7898026157966536, 0.0405]
          orientation: [0, 0, 0, 1]
        - position: [1.0958765208368169, -0.7898026157966536, 0.4785]
          orientation: [0, 0, 0, 1]
        - position: [0.681376520836817, -0.7898026157966536, 0.813]
          orientation: [0, 0, 0, 1]
        - position: [0.681376520836817, -1.1708026157966536, 0.4105]
          orientation: [0, 0, 0, 1]
        - position: [0.681376520836817, -0.40880261579665356, 0.4105]
          orientation: [0, 0, 0, 1]
        - position: [0.6858765208368169, -0.7898026157966536, 0.463]
          orientation: [0, 0, 0, 1]
        - position: [0.804376520836817, 0.4376973842033464, 0.3435]
          orientation: [0, 0, 0, 1]
        - position: [0.501876520836817, 0.4376973842033464, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [1.1068765208368168, 0.4376973842033464, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [0.804376520836817, -0.27230261579665355, 0.78]
          orientation: [0, 0, 0, 1]
        - position: [0.804376520836817, 0.8221973842033464, 0.78]
          orientation: [0, 0, 0, 1]
