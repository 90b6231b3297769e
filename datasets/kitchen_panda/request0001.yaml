workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.8499796100214517, 1.0662522237276681, -1.9675235552960677, -0.9708907879752426, 1.8348008052735638, 2.4976044252618332, -2.773382100867796, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.468928075805451
      - joint_name: panda_joint2
        position: -1.2637908148897417
      - joint_name: panda_joint3
        position: 2.9671
      - joint_name: panda_joint4
        position: -1.601507388059309
      - joint_name: panda_joint5
        position: 2.421798056817207
      - joint_name: panda_joint6
        position: 1.6828805783584515
      - joint_name: panda_joint7
        position: 1.087281454984585
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
