workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [-1.281643562585257, 0.38443011875354616, 0.698125956114406, 1.5711825588182522, -1.0975714971893573, -1.1041567788407218, -0.6490623335470108, 0.00115049, 0.0145728, 0.00230097, 1.41586, -0.00115049, 0.253107, -0.18868]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.4215021735864106
      - joint_name: left_s1
        position: -0.3083906506209809
      - joint_name: left_e0
        position: 1.3535850625464194
      - joint_name: left_e1
        position: 2.095159978892458
      - joint_name: left_w0
        position: -0.1551771931616055
      - joint_name: left_w1
        position: -0.8324957576121691
      - joint_name: left_w2
        position: -1.106215602272852
planner_id: RRTConnectkConfigDefault
group_name: left_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
