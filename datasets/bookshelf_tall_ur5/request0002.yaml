workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.4801751101892605
      - joint_name: shoulder_lift_joint
        position: -1.984205913345498
      - joint_name: elbow_joint
        position: 2.419534935469654
      - joint_name: wrist_1_joint
        position: -0.43222236559944927
      - joint_name: wrist_2_joint
        position: 0.9866789559377646
      - joint_name: wrist_3_joint
        position: -3.1382903700596376
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
