# A dense joint path (2000 waypoints, as a sampling-based planner or MoveIt writes one) read from a
# CSV file whose header names the URDF's joints, in its own order, with their unit; timed
# jerk-limited through a C4 quintic spline. Limits as examples/joint_line_urdf_only.yaml.
scenario: joint_path_from_csv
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
  interpolation: quintic_spline
  waypoints_file: paths/puma560_dense_path.csv
  fit_tolerance_rad: 1.0e-4  # the spline through the fewest waypoints within 0.1 mrad of all
