workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.71507796616948, 0.08173187652239529, -0.6374944505301732, -2.581268367142864, -1.4208356066970529, 0.00432980072903182]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.710420233973268
      - joint_name: shoulder_lift_joint
        position: 0.1903506663885028
      - joint_name: elbow_joint
        position: 0.33147070784694405
      - joint_name: wrist_1_joint
        position: 2.6148137959846403
      - joint_name: wrist_2_joint
        position: -1.425389721027832
      - joint_name: wrist_3_joint
        position: 0.0055511085164452805
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
