workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.8042047568863415, -2.2455523975766716, 0.10150903079452966, 2.13421159731968, -1.34324025156012, 3.14159265]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.7734054066409777
      - joint_name: shoulder_lift_joint
        position: -0.42385790664602435
      - joint_name: elbow_joint
        position: 1.5801271588663253
      - joint_name: wrist_1_joint
        position: -1.1669697544498938
      - joint_name: wrist_2_joint
        position: 0.3724104907315762
      - joint_name: wrist_3_joint
        position: 3.14159265
planner_id: RRTConnectkConfigDefault
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
