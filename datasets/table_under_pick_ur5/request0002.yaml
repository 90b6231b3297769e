workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.342635514920029, 1.422405066079738, -2.1265580737875993, -2.4377992519761307, -1.385759973893024, 0.0003200349517965031]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.3444878661758588
      - joint_name: shoulder_lift_joint
        position: -1.837020677383232
      - joint_name: elbow_joint
        position: -1.2073592880243555
      - joint_name: wrist_1_joint
        position: 3.042824819154564
      - joint_name: wrist_2_joint
        position: -1.3016895888760058
      - joint_name: wrist_3_joint
        position: 3.140505299483109
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
