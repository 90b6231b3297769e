workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.2536807641647082, 1.5160681039969708, 0.6924932244169574, -1.2158820940917145, 2.8973, 2.153883277954985, 0.2126147167393801, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.7884899786933532
      - joint_name: panda_joint2
        position: -0.8744840425308482
      - joint_name: panda_joint3
        position: 2.8973
      - joint_name: panda_joint4
        position: -0.9235450647697717
      - joint_name: panda_joint5
        position: -2.4891397449912778
      - joint_name: panda_joint6
        position: 2.9094022929174232
      - joint_name: panda_joint7
        position: 0.3343709034107322
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
