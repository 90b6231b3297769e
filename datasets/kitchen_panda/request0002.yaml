workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-2.214714043346481, -0.7331280220143591, 1.6987953132282019, -0.998504945345154, 1.230805716716109, 2.7771508012102544, -2.7730449567203097, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.19649621215885923
      - joint_name: panda_joint2
        position: 1.4458626987617964
      - joint_name: panda_joint3
        position: -0.5309582656419616
      - joint_name: panda_joint4
        position: -1.6949797986579198
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 1.452977126119072
      - joint_name: panda_joint7
        position: 1.3063682669628496
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
