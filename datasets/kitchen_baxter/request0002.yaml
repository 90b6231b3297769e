workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-0.00345146, 0.0118884, 0.00421845, 1.39861, 0.0145728, 0.238918, 0.00076699, 0.9932398907386388, -1.2126284569011612, 0.26424425439910376, 1.075521153598615, 1.7824563602002923, -0.47046821474377376, -1.9030231965798687]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: right_s0
        position: 0.22847893805173658
      - joint_name: right_s1
        position: 0.08232797313405973
      - joint_name: right_e0
        position: 0.05219676394063601
      - joint_name: right_e1
        position: 1.4392946615953222
      - joint_name: right_w0
        position: -0.5663035589343234
      - joint_name: right_w1
        position: -1.4967130977682033
      - joint_name: right_w2
        position: -0.017134621842221667
planner_id: RRTConnectkConfigDefault
group_name: right_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
