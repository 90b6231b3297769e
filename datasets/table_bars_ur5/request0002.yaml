workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.7104031080401234, -0.5248359845049623, 0.6369207495267895, 3.0270062166166776, -1.425397041271455, 0.003613301492610654]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.7104155795366083
      - joint_name: shoulder_lift_joint
        position: 0.18970960039576465
      - joint_name: elbow_joint
        position: 0.3325238474647424
      - joint_name: wrist_1_joint
        position: 2.616960369514525
      - joint_name: wrist_2_joint
        position: -1.4253850485971427
      - joint_name: wrist_3_joint
        position: 0.003598433231702368
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
