workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.11281334791593
      - joint_name: panda_joint2
        position: 1.0941752146140071
      - joint_name: panda_joint3
        position: 1.5718055149602577
      - joint_name: panda_joint4
        position: -1.9391174502470476
      - joint_name: panda_joint5
        position: -2.8898311099012224
      - joint_name: panda_joint6
        position: 2.479229055270704
      - joint_name: panda_joint7
        position: -0.5311222241384026
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
