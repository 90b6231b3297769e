workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.7170286760597977, -0.5320759751118613, 0.6523813029298176, 3.0183555949624385, -1.4151460884807388, 0.0029997486553176855]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.7104156149711338
      - joint_name: shoulder_lift_joint
        position: 0.19009339629620145
      - joint_name: elbow_joint
        position: 0.3317714903096138
      - joint_name: wrist_1_joint
        position: 2.6169045963760853
      - joint_name: wrist_2_joint
        position: -1.4253848513362932
      - joint_name: wrist_3_joint
        position: 0.002954045983307635
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
