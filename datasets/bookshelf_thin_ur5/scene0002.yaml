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
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.0866490406904277, 0.10760716547293919, 0.44000000000000006]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8028457767770169, 0.00023743468024312042, 0.44000000000000006]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7217132008679547, 0.7565420676416784, 0.6900000000000001]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5028411862031633, 0.5337105233440537, 0.6900000000000001]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.0675734663673895, 0.1415276649315703, 0.9400000000000001]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7932029412653716, 0.01738448311051731, 0.9400000000000001]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8019884742977147, 0.6137952584078923, 1.19]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.40625676306354913, 0.705458530368027, 1.19]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.0119988675970102, 0.24035132893143113, 1.44]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7937379822514046, 0.016433064444440412, 1.44]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 0.35]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 0.6]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 0.85]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 1.1]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 1.35]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 0.9]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7814594465620521, 0.44628919446106313, 1.6]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7650559652532221, -0.1365752201337471, 0.82]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2748866013590219, 0.7350519907193533, 0.82]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.2880322917650824, 0.15752639820277306, 0.82]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7978629278708822, 1.0291536090558735, 0.82]
          orientation: [0, 0, 0.9673745941601682, 0.2533503395960814]
