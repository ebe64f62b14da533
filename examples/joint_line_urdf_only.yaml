# A joint-space line of the Puma 560 from its URDF alone, as a MoveIt user brings it: no drive file
# (rigid bodies with the URDF's <dynamics>), velocity and torque limits from the URDF's <limit>,
# acceleration and jerk limits from a MoveIt joint_limits.yaml. `cograsp check` shows where each
# limit came from.
scenario: joint_line_urdf_only
mode: joint_space
robot:
  name: puma560
  urdf: robots/puma560.urdf
  base_link: base_link
  tip_link: flange
  limits:
    joint_limits_yaml: robots/puma560.joint_limits.yaml
    torque_N_m: urdf
path:
  interpolation: linear
  waypoints_rad:
    - [0.0, -0.3, 0.2, 0.0, 0.4, 0.0]
    - [1.2, 0.4, -0.6, 1.5, 0.9, 1.1]
