workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.20221578096302764, 0.05, 0, 0, 0.003743352774396729, 0.7064069585976099, 0.008290869979484645, -1.1484049663019238, -3.121205930801058, -0.43731500912385385, 3.122775291574452, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.03831936671728048
      - joint_name: shoulder_pan_joint
        position: 0.0015593175195099042
      - joint_name: shoulder_lift_joint
        position: 0.5053857506833728
      - joint_name: upperarm_roll_joint
        position: -0.0219116684777539
      - joint_name: elbow_flex_joint
        position: 0.16855875890506467
      - joint_name: forearm_roll_joint
        position: -3.124088349401484
      - joint_name: wrist_flex_joint
        position: 0.6689149629546131
      - joint_name: wrist_roll_joint
        position: -3.1411036773550802
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
