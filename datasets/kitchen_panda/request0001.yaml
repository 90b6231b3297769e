workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.868753712558194, 1.0191921373131612, -1.8922258441031548, -0.9663385918455799, 1.754147675048057, 2.5387463733131828, -2.783743535444392, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.5377174867978587
      - joint_name: panda_joint2
        position: -1.2759273748255078
      - joint_name: panda_joint3
        position: 2.8973
      - joint_name: panda_joint4
        position: -1.6085499176970028
      - joint_name: panda_joint5
        position: 2.483459697631561
      - joint_name: panda_joint6
        position: 1.645614356125641
      - joint_name: panda_joint7
        position: 1.1238770087540002
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
