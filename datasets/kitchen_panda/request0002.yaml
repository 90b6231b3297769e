workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.212566189385755, -0.8308098450721692, 1.536585529670443, -0.9868280383922698, 1.4265708916007724, 2.6967019872336793, -2.801422150827123, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.12361769222686396
      - joint_name: panda_joint2
        position: 1.462715504186042
      - joint_name: panda_joint3
        position: -0.5897797840585438
      - joint_name: panda_joint4
        position: -1.724298627194997
      - joint_name: panda_joint5
        position: 2.9671
      - joint_name: panda_joint6
        position: 1.4358578103226898
      - joint_name: panda_joint7
        position: 1.3640938314870763
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
