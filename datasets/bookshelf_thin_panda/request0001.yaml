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
        position: 1.3326844865982193
      - joint_name: panda_joint2
        position: -1.628654313183333
      - joint_name: panda_joint3
        position: -1.264775929771217
      - joint_name: panda_joint4
        position: -1.6437467594174817
      - joint_name: panda_joint5
        position: -1.2637701467444151
      - joint_name: panda_joint6
        position: 2.8144184853743237
      - joint_name: panda_joint7
        position: -2.685485703647668
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
