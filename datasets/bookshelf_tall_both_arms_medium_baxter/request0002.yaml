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
        position: -0.9613061151941855
      - joint_name: left_s1
        position: 0.6122711190142476
      - joint_name: left_e0
        position: 0.02248496745079196
      - joint_name: left_e1
        position: 0.13973986672689953
      - joint_name: left_w0
        position: -0.17556945096965965
      - joint_name: left_w1
        position: -0.747831166810261
      - joint_name: left_w2
        position: 0.10487437963097626
      - joint_name: right_s0
        position: 1.2986685301332919
      - joint_name: right_s1
        position: -0.41952947877993024
      - joint_name: right_e0
        position: 0.4046631147496518
      - joint_name: right_e1
        position: 0.6231013571914219
      - joint_name: right_w0
        position: 1.0561356541844342
      - joint_name: right_w1
        position: -0.8249681510659359
      - joint_name: right_w2
        position: -1.3632601476654578
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
