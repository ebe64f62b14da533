# Limits from a joint_limits.yaml that promises a jerk limit it does not give.
scenario: bad_moveit
mode: joint_space
robot:
  name: puma560
  urdf: ../../examples/robots/puma560.urdf
  base_link: base_link
  tip_link: flange
  limits:
    joint_limits_yaml: moveit_limits_without_max.yaml
path:
  interpolation: linear
  waypoints_rad:
    - [0.0, -0.3, 0.2, 0.0, 0.4, 0.0]
    - [1.2, 0.4, -0.6, 1.5, 0.9, 1.1]
