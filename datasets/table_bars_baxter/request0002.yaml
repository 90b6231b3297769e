workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2, right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
    position: [0.9544354394176046, -0.9300337042081691, -2.321731948175012, 2.41320332254009, 2.3283577298765477, 0.9137486318208591, -1.9953715027334236, -1.70167993878, -1.2796805373736873, 2.7077950498132854, 2.2820042869614037, 0.4732356631107584, -0.5172327765524926, -0.5367032839502742]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: left_s0
        position: 1.182489954223286
      - joint_name: left_s1
        position: 1.0183924020121093
      - joint_name: left_e0
        position: -0.7056314374598539
      - joint_name: left_e1
        position: 2.252515380240401
      - joint_name: left_w0
        position: 0.9026865089631947
      - joint_name: left_w1
        position: -0.662333400397604
      - joint_name: left_w2
        position: 1.959486459076647
      - joint_name: right_s0
        position: 0.3087053848381621
      - joint_name: right_s1
        position: -0.27002169538625337
      - joint_name: right_e0
        position: 0.3939170010126872
      - joint_name: right_e1
        position: 2.484265553749357
      - joint_name: right_w0
        position: 2.7702857134623686
      - joint_name: right_w1
        position: 2.020879805518838
      - joint_name: right_w2
        position: 2.5738823127474983
planner_id: RRTConnectkConfigDefault
group_name: both_arms
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
