workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.9971707261603617, 1.7628, -0.8978713330792334, -1.4478501529296535, -2.134218506964698, 2.3186767091562426, 1.3196027524374296, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.4990201722055394
      - joint_name: panda_joint2
        position: 0.663132443571606
      - joint_name: panda_joint3
        position: -0.5298334005216531
      - joint_name: panda_joint4
        position: -1.546940735596475
      - joint_name: panda_joint5
        position: -2.880432458429426
      - joint_name: panda_joint6
        position: 2.6011922313595397
      - joint_name: panda_joint7
        position: 0.8792997506457201
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
