# A joint-space line of the Franka Emika Panda (7 joints) from its URDF alone: velocity and torque
# limits from the URDF's <limit>, acceleration and jerk limits from a MoveIt joint_limits.yaml (the
# Franka documentation's). From the "ready" pose to a pose across the workspace.
scenario: panda_joint_line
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
  interpolation: linear
  waypoints_rad:
    - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    - [1.2, 0.2, -0.8, -1.5, 0.9, 2.4, -0.6]
