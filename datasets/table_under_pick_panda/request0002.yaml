workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.7894601077359849, 1.7713083031695227, 0.4260633346535072, -0.8119291467788555, 2.758696243516365, 2.215106076635706, 0.5836173058555439, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.6449665881843538
      - joint_name: panda_joint2
        position: 0.9348144200231422
      - joint_name: panda_joint3
        position: -0.753096850707139
      - joint_name: panda_joint4
        position: -1.3779646011889362
      - joint_name: panda_joint5
        position: -2.9671
      - joint_name: panda_joint6
        position: 2.606229340474221
      - joint_name: panda_joint7
        position: 1.223541837982772
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
