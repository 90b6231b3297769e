# Velocity (rad/s, m/s) and acceleration (rad/s^2, m/s^2) limits of the Panda's joints,
# overriding or adding to the URDF's (MoveIt's joint_limits.yaml layout). The
# accelerations are the Panda's jerk-safe values.
joint_limits:
  panda_joint1: {has_velocity_limits: true, max_velocity: fast, has_acceleration_limits: true, max_acceleration: 3.75}
  panda_joint2: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 1.875}
  panda_joint3: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 2.5}
  panda_joint4: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 3.125}
  panda_joint5: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 3.75}
  panda_joint6: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 5.0}
  panda_joint7: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 5.0}
  panda_finger_joint1: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: true, max_acceleration: 0.1}
  panda_finger_joint2: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: true, max_acceleration: 0.1}
