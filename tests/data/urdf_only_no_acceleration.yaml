# A URDF-only joint-space scenario without any acceleration limit: refused, naming the joint.
scenario: no_acceleration
mode: joint_space
robot:
  name: puma560
  urdf: ../../examples/robots/puma560.urdf
  base_link: base_link
  tip_link: flange
  limits:
    jerk_rad_s3: [60, 40, 60, 200, 200, 300]
path:
  interpolation: linear
  waypoints_rad:
    - [0.0, -0.3, 0.2, 0.0, 0.4, 0.0]
    - [1.2, 0.4, -0.6, 1.5, 0.9, 1.1]
