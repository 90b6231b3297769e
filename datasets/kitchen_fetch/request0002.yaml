workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.07434983291186248, 0.05, 0, 0, -0.12278074817171811, -1.1292603440634323, 0.17745331732663697, -0.03766974924788215, 3.106271962600886, -1.1657721630386244, 3.074633904268352, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.21708537407421652
      - joint_name: shoulder_pan_joint
        position: -1.51074223237621
      - joint_name: shoulder_lift_joint
        position: 0.7219756970071792
      - joint_name: upperarm_roll_joint
        position: -1.627780863890033
      - joint_name: elbow_flex_joint
        position: -0.699471065902574
      - joint_name: forearm_roll_joint
        position: 0.14024587927466803
      - joint_name: wrist_flex_joint
        position: -0.8301022372952516
      - joint_name: wrist_roll_joint
        position: 0.752612957510039
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
