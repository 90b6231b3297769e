workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.7103069160399471, 0.07988601085724015, -0.6359196807972853, -2.5805112128387258, -1.4264098241673235, 0.004282428381708394]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.709359509992443
      - joint_name: shoulder_lift_joint
        position: 0.18707166625938482
      - joint_name: elbow_joint
        position: 0.33829990916867114
      - joint_name: wrist_1_joint
        position: 2.6112017381466184
      - joint_name: wrist_2_joint
        position: -1.4363737589786378
      - joint_name: wrist_3_joint
        position: 0.005684676259848873
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
