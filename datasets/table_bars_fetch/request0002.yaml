workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.24874516622231235, 0.05, 0, 0, 0.2012104474559461, 0.6968746510331971, 0.5029570274280225, -1.0826404533108225, 0.3292607199635493, 0.3901972093144401, -0.693079508569646, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0
      - joint_name: shoulder_pan_joint
        position: 0.14414880753698645
      - joint_name: shoulder_lift_joint
        position: 0.727228302789176
      - joint_name: upperarm_roll_joint
        position: -2.4425615443007853
      - joint_name: elbow_flex_joint
        position: 0.49137598554064127
      - joint_name: forearm_roll_joint
        position: 2.0650798096157277
      - joint_name: wrist_flex_joint
        position: -0.3657492373631539
      - joint_name: wrist_roll_joint
        position: 0.5199897151548974
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
