# A MoveIt joint_limits.yaml that says joint_2 has a jerk limit but gives none.
joint_limits:
  joint_1: {has_acceleration_limits: true, max_acceleration: 8.0, has_jerk_limits: true, max_jerk: 60.0}
  joint_2: {has_acceleration_limits: true, max_acceleration: 6.0, has_jerk_limits: true}
