workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.2048429305371943, 0.6368798656012528, 0.26807955572478487, -1.0268449308507852, -2.8973, 3.060542924500618, 0.39315332332304315, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.456158661742448
      - joint_name: panda_joint2
        position: -1.7546401090691137
      - joint_name: panda_joint3
        position: -1.9339534563531182
      - joint_name: panda_joint4
        position: -1.0874837061595446
      - joint_name: panda_joint5
        position: 2.4341907038812463
      - joint_name: panda_joint6
        position: 2.55050944429448
      - joint_name: panda_joint7
        position: 0.01872297810598449
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
