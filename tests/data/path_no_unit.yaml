# A joint path from tests/data/path_no_unit.csv.
scenario: path_no_unit
mode: joint_space
robot:
  name: puma560
  urdf: ../../examples/robots/puma560.urdf
  base_link: base_link
  tip_link: flange
  limits: {velocity_rad_s: [2, 2, 2, 4, 4, 5], acceleration_rad_s2: [6, 5, 8, 20, 20, 25], jerk_rad_s3: [40, 30, 60, 200, 200, 300]}
path:
  interpolation: quintic_spline
  waypoints_file: path_no_unit.csv
