workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.20911865436557936, 0.6363043777037164, 0.27120530626953077, -1.0308432915008938, -2.9245557105137125, 3.0580563676460057, 0.4156021760420893, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.7352947851794878
      - joint_name: panda_joint2
        position: 1.8326
      - joint_name: panda_joint3
        position: 1.3835765962068942
      - joint_name: panda_joint4
        position: -1.0917519496879737
      - joint_name: panda_joint5
        position: 2.3919359973649486
      - joint_name: panda_joint6
        position: 2.6478319731244815
      - joint_name: panda_joint7
        position: -0.13943639907451608
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
