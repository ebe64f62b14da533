#include "planner_host/planner/robot_limits.hpp"

#include <utility>

namespace cograsp::planner {

std::vector<JointLimit> robot_limits(const scenario::RobotSetup& rs) {
  std::vector<JointLimit> out;
  for (int j = 0; j < rs.joints(); ++j) {
    JointLimit l;
    l.robot = rs.name;
    l.joint = rs.robot.joints[j].name;
    l.velocity = rs.limits.velocity_rad_s[j];
    l.acceleration = rs.limits.acceleration_rad_s2[j];
    l.jerk = rs.limits.jerk_rad_s3[j];
    if (rs.limits.has_torque) {
      const auto& curve = rs.robot.joints[j].drive.torque_speed;
      if (rs.limits.torque_from_drives) {
        std::vector<double> speed, torque;
        for (const auto& pt : curve) {
          speed.push_back(pt.speed_rad_s);
          torque.push_back(rs.limits.torque_N_m[j] * pt.torque_N_m / curve.front().torque_N_m);
        }
        l.torque = TorqueCurve(std::move(speed), std::move(torque));
      } else {
        l.torque = TorqueCurve({0.0}, {rs.limits.torque_N_m[j]});
      }
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace cograsp::planner
