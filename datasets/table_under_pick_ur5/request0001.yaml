workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.9666310731067118, -0.3421349087357973, 1.6764594421472734, 1.8087147686047151, -1.6104934095994945, 0.0015582482300508967]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.9256142551898471
      - joint_name: shoulder_lift_joint
        position: -1.070902703121853
      - joint_name: elbow_joint
        position: 1.064906748476133
      - joint_name: wrist_1_joint
        position: 0.005177426496777163
      - joint_name: wrist_2_joint
        position: 1.5664442032959698
      - joint_name: wrist_3_joint
        position: 3.1415831311406186
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
