// Test helper: a joint-space scenario file for one shipped robot (examples/robots), written to the
// temporary directory, through waypoints (linear, or a quintic spline through more than two).
#pragma once

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::test {

struct JointSpaceLimits {
  std::array<double, 6> velocity_rad_s{}, acceleration_rad_s2{}, jerk_rad_s3{};
  std::vector<double> torque_N_m;         // empty: torques not limited
  bool torque_speed_from_drives = false;  // the torque limit falls with speed as the drive file says
};

// Returns the file's path; `file_stem` names it in the temporary directory.
inline std::string joint_space_scenario(const std::string& file_stem,
                                        const std::vector<std::array<double, 6>>& waypoints,
                                        const JointSpaceLimits& limits, const std::string& robot = "racer3",
                                        int N_s = 100, int N_z = 1000) {
  auto list = [](const auto& x) {
    std::string s = "[";
    for (std::size_t i = 0; i < x.size(); ++i) s.append(i ? ", " : "").append(std::to_string(x[i]));
    return s + "]";
  };
  const std::string robots = source_path("examples/robots/");
  std::string y = "scenario: " + file_stem + "\nmode: joint_space\nrobot:\n  name: r\n  urdf: " + robots + robot +
                  ".urdf\n  drives: " + robots + robot +
                  ".drives.yaml\n  base_link: base_link\n  tip_link: flange\n  limits:\n    velocity_rad_s: " +
                  list(limits.velocity_rad_s) + "\n    acceleration_rad_s2: " + list(limits.acceleration_rad_s2) +
                  "\n    jerk_rad_s3: " + list(limits.jerk_rad_s3) + "\n";
  if (!limits.torque_N_m.empty()) y += "    torque_N_m: " + list(limits.torque_N_m) + "\n";
  if (limits.torque_speed_from_drives) y += "    torque_speed: drives\n";
  y += "path:\n  interpolation: ";
  y += waypoints.size() > 2 ? "quintic_spline" : "linear";
  y += "\n  waypoints_rad:\n";
  for (const auto& w : waypoints) y.append("    - ").append(list(w)).append("\n");
  y += "planner: {N_s: " + std::to_string(N_s) + ", N_z: " + std::to_string(N_z) + ", N_ch: 10}\n";
  const std::string path = test::scratch_path("cograsp_" + file_stem + ".yaml").string();
  std::ofstream(path) << y;
  return path;
}

}  // namespace cograsp::test
