workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.00076699, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.9262243538678652
      - joint_name: left_s1
        position: -1.1782853175656043
      - joint_name: left_e0
        position: -0.15788535380315122
      - joint_name: left_e1
        position: 2.0143074752928283
      - joint_name: left_w0
        position: -0.617007986469789
      - joint_name: left_w1
        position: -0.9574942322950808
      - joint_name: left_w2
        position: 0.449638173934553
      - joint_name: right_s0
        position: 1.2345791575174199
      - joint_name: right_s1
        position: -0.2214045932988153
      - joint_name: right_e0
        position: 0.44588319167700663
      - joint_name: right_e1
        position: 1.2200359872295616
      - joint_name: right_w0
        position: 0.3557038120382876
      - joint_name: right_w1
        position: -1.1519363860746201
      - joint_name: right_w2
        position: -0.6068659062538522
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
