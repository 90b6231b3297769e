workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.38615, 0.05, 0, 0, 0.6785082930589632, -0.7471916491921642, -1.785819164638228, 1.6226602918014126, -0.8242482304249332, -1.0758402826100244, 1.7110788139924373, 0.05, 0.05]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0
      - joint_name: shoulder_pan_joint
        position: -0.8457618821156068
      - joint_name: shoulder_lift_joint
        position: 0.9108922698440871
      - joint_name: upperarm_roll_joint
        position: 0.5744231193397076
      - joint_name: elbow_flex_joint
        position: -1.4795041113811804
      - joint_name: forearm_roll_joint
        position: -1.9881805449797825
      - joint_name: wrist_flex_joint
        position: -1.5063501340664707
      - joint_name: wrist_roll_joint
        position: 2.0235384908648553
planner_id: RRTConnectkConfigDefault
group_name: arm_with_torso
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
