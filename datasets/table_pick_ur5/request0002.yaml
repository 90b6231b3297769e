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
        position: -1.344910808050617
      - joint_name: shoulder_lift_joint
        position: -2.026282041702236
      - joint_name: elbow_joint
        position: -1.753888803876369
      - joint_name: wrist_1_joint
        position: -2.5015453104388055
      - joint_name: wrist_2_joint
        position: -1.3047872073460354
      - joint_name: wrist_3_joint
        position: -3.141513576972098
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
