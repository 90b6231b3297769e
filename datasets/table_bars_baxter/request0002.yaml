workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [0.5135359338881412, -0.4330098068921476, -2.2162268854276523, 2.438923101787024, -0.7716812450514537, -1.2951491606440078, 1.6080525473471623, 0.6311034738084963, 0.536491994137452, 2.9653324971141166, 2.6156292994981416, -3.059, 2.063843921554023, 0.18315663273740007]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -0.9011633639582671
      - joint_name: left_s1
        position: 0.16080331531691433
      - joint_name: left_e0
        position: -1.056759711078363
      - joint_name: left_e1
        position: 1.8820198848130454
      - joint_name: left_w0
        position: -3.0512486583552327
      - joint_name: left_w1
        position: 2.053829308162678
      - joint_name: left_w2
        position: -2.0539642419903523
      - joint_name: right_s0
        position: 1.6660180266829057
      - joint_name: right_s1
        position: -0.5015214413502925
      - joint_name: right_e0
        position: 0.15047060624668465
      - joint_name: right_e1
        position: 1.9123516601967954
      - joint_name: right_w0
        position: 0.937487703134207
      - joint_name: right_w1
        position: -1.57079632679
      - joint_name: right_w2
        position: -0.20924483256722315
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
