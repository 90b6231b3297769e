workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.00076699, 1.1980444155456151, -0.5875121122665361, -1.2289273912111311, 0.14012598350214944, 0.6631223747320505, 0.5911951695395394, 0.4100199501534719]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: right_s0
        position: -0.29210583693440495
      - joint_name: right_s1
        position: 1.0139025031288453
      - joint_name: right_e0
        position: 1.9607787790300182
      - joint_name: right_e1
        position: 0.7998241789614986
      - joint_name: right_w0
        position: -3.059
      - joint_name: right_w1
        position: -0.5151094185709766
      - joint_name: right_w2
        position: 0.44756569976264604
planner_id: RRTConnectkConfigDefault
group_name: right_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
