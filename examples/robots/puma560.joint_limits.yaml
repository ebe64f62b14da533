# Acceleration and jerk limits of the Puma 560's joints in MoveIt's joint_limits.yaml format, for
# URDF-only scenarios (examples/joint_line_urdf_only.yaml): the velocity comes from the URDF's
# <limit velocity>. Illustrative values, of the order of the arm's published accelerations; not
# data-sheet figures.
joint_limits:
  joint_1: {has_velocity_limits: false, has_acceleration_limits: true, max_acceleration: 8.0, has_jerk_limits: true, max_jerk: 60.0}
  joint_2: {has_acceleration_limits: true, max_acceleration: 6.0, has_jerk_limits: true, max_jerk: 40.0}
  joint_3: {has_acceleration_limits: true, max_acceleration: 8.0, has_jerk_limits: true, max_jerk: 60.0}
  joint_4: {has_acceleration_limits: true, max_acceleration: 20.0, has_jerk_limits: true, max_jerk: 200.0}
  joint_5: {has_acceleration_limits: true, max_acceleration: 20.0, has_jerk_limits: true, max_jerk: 200.0}
  joint_6: {has_acceleration_limits: true, max_acceleration: 25.0, has_jerk_limits: true, max_jerk: 300.0}
