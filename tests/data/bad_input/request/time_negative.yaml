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
        position: 0.6717942870841717
      - joint_name: panda_joint2
        position: 0.7024638823823219
      - joint_name: panda_joint3
        position: -0.7281903898706998
      - joint_name: panda_joint4
        position: -2.0908255526376833
      - joint_name: panda_joint5
        position: -2.8730322454990485
      - joint_name: panda_joint6
        position: 2.154724368549518
      - joint_name: panda_joint7
        position: 1.1087298588953698
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: -5
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
