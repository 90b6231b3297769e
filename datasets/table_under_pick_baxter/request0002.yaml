workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [1.70167993878, 0.332497992464927, -0.6887219319920616, 2.1441708529294163, 0.8505239965461595, -1.5495386846294905, 1.1180689986757444, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: 1.701332600935782
      - joint_name: left_s1
        position: -0.15521992553327996
      - joint_name: left_e0
        position: -1.7660907504813235
      - joint_name: left_e1
        position: 2.2152965536434603
      - joint_name: left_w0
        position: -0.25922245131471805
      - joint_name: left_w1
        position: -1.279326686970907
      - joint_name: left_w2
        position: 1.6343571969584036
planner_id: RRTConnectkConfigDefault
group_name: left_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
