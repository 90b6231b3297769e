workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.3032528920374128, 0.05, 0, 0, 1.3177781122986387, 1.1541108892261758, -2.2607866864713952, -0.0801171311843845, -1.0805344611998624, 1.1990137222049921, -3.126374014652179, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3469555790816001
      - joint_name: shoulder_pan_joint
        position: 1.0355587403148123
      - joint_name: shoulder_lift_joint
        position: 1.2464822741250605
      - joint_name: upperarm_roll_joint
        position: -0.5848007317692194
      - joint_name: elbow_flex_joint
        position: -1.5956404547083507
      - joint_name: forearm_roll_joint
        position: -0.21901141074266425
      - joint_name: wrist_flex_joint
        position: 0.3157817605883929
      - joint_name: wrist_roll_joint
        position: 0.38713686069891373
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
