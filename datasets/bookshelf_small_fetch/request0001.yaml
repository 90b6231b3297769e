workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.37566631621628527
      - joint_name: shoulder_pan_joint
        position: -0.29376116821546594
      - joint_name: shoulder_lift_joint
        position: 0.579569582199902
      - joint_name: upperarm_roll_joint
        position: 1.5665918890513655
      - joint_name: elbow_flex_joint
        position: 1.2614731983996357
      - joint_name: forearm_roll_joint
        position: 2.189539913128731
      - joint_name: wrist_flex_joint
        position: 0.42983741952855703
      - joint_name: wrist_roll_joint
        position: 2.0048867811668747
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
