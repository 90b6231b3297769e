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
      - joint_name: right_s0
        position: -0.02047216813883579
      - joint_name: right_s1
        position: -0.27781581928810184
      - joint_name: right_e0
        position: -0.1332668800732825
      - joint_name: right_e1
        position: 1.227589275325078
      - joint_name: right_w0
        position: 0.22593099791318919
      - joint_name: right_w1
        position: 0.6356199178707005
      - joint_name: right_w2
        position: 0.2119263555823762
planner_id: RRTConnectkConfigDefault
group_name: right_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
