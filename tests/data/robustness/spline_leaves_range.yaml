# A quintic spline whose waypoints lie inside joint 2's range (up to 134 deg of 134.9) but which
# leaves it between them: `check` must fail it (issue 22). Otherwise examples/joint_line.yaml:
# one Racer 3 moving in joint space, time-optimal under
# the paper's Table I velocity, acceleration (assumed, see paper_moderate.yaml) and moderate jerk
# limits, with its torques and the drive characteristic.
scenario: joint_line
mode: joint_space
robot:
  name: racer3
  urdf: ../../../examples/robots/racer3.urdf
  drives: ../../../examples/robots/racer3.drives.yaml
  base_link: base_link
  tip_link: flange
  limits:
    velocity_deg_s: [396, 405, 450, 540, 540, 810]
    acceleration_deg_s2: [23870, 24140, 25460, 27890, 27890, 34150]
    jerk_deg_s3: [2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5, 2.5e5]
    torque_N_m: [328, 320, 145, 61, 61, 40]
    torque_speed: drives
path:
  interpolation: quintic_spline
  waypoints_deg:
    - [-60, 10, -70, 0, 40, 0]
    - [-50, 130, -60, 10, 30, 10]
    - [60, 134, -40, 90, -30, 120]
    - [70, 10, -30, 100, -40, 130]
planner: {N_s: 102, N_z: 1020, N_ch: 10}
