workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.8120964497344474, -1.9564361801348158, -0.8383486703622398, -0.3560032370058964, 1.3257629035246548, -0.0030535359996950034]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.710501569554072
      - joint_name: shoulder_lift_joint
        position: -0.30057160955331225
      - joint_name: elbow_joint
        position: 1.4171035020362934
      - joint_name: wrist_1_joint
        position: -1.1234451524374054
      - joint_name: wrist_2_joint
        position: 0.4220298628285774
      - joint_name: wrist_3_joint
        position: 3.14159265
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
