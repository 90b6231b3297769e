workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.02137049256796273, 0.05, 0, 0, -0.504845020987651, 1.3658835168018677, -1.4691393565521678, -1.6129330737826924, 1.871041723854603, -0.5690260107831896, -1.6834818742484714, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.34266907029993554
      - joint_name: shoulder_pan_joint
        position: 0.8274092930204284
      - joint_name: shoulder_lift_joint
        position: -0.16482498056258665
      - joint_name: upperarm_roll_joint
        position: 2.61561528966904
      - joint_name: elbow_flex_joint
        position: -1.8355430196963276
      - joint_name: forearm_roll_joint
        position: 0.28006974756842656
      - joint_name: wrist_flex_joint
        position: 1.483324882054148
      - joint_name: wrist_roll_joint
        position: -2.623540766356498
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
