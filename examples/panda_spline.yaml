# The Panda through five waypoints on a C4 quintic spline, limits as in panda_joint_line.yaml: a
# path a sampling-based planner could have left, timed jerk-limited and time-optimally.
scenario: panda_spline
mode: joint_space
robot:
  name: panda
  urdf: robots/panda.urdf
  base_link: panda_link0
  tip_link: panda_link8
  limits:
    joint_limits_yaml: robots/panda.joint_limits.yaml
    torque_N_m: urdf
path:
  interpolation: quintic_spline
  waypoints_rad:
    - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    - [0.6, -0.3, -0.4, -2.0, 0.5, 1.9, 0.3]
    - [1.1, 0.1, -0.2, -1.6, 0.2, 2.3, -0.2]
    - [0.5, 0.4, 0.5, -1.2, -0.6, 2.0, 0.4]
    - [-0.4, -0.2, 0.3, -1.9, -0.2, 1.4, 1.2]
