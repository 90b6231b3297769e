workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [0.3031108702432781, -0.13301365723150355, -2.2548236341479666, 2.483929613890015, -0.6471366696965425, -1.542080664156548, 1.8473657533124723, 1.70167993878, 0.14008430622151308, -2.4250710055522515, 2.5514803931325942, 2.5500482776334104, 1.7414664416719046, -0.9969747604554215]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: -1.1521104614248143
      - joint_name: left_s1
        position: -0.35247963332205745
      - joint_name: left_e0
        position: 0.26116159485156837
      - joint_name: left_e1
        position: 2.4907377563789708
      - joint_name: left_w0
        position: 2.845292343046522
      - joint_name: left_w1
        position: 2.046663635504214
      - joint_name: left_w2
        position: 2.7454081230231515
      - joint_name: right_s0
        position: 0.2762552805968047
      - joint_name: right_s1
        position: -0.26623880793833166
      - joint_name: right_e0
        position: 0.42145097414052324
      - joint_name: right_e1
        position: 2.4932293473720955
      - joint_name: right_w0
        position: 2.751257202002628
      - joint_name: right_w1
        position: 2.007497518448494
      - joint_name: right_w2
        position: 2.5280376963482505
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
