#include "planner_host/task/check_report.hpp"

#include <cmath>
#include <cstdio>

namespace cograsp::task {

nlohmann::json check_report(const TaskModel& model) {
  const scenario::Scenario& s = model.scenario();
  nlohmann::json out;
  out["scenario"] = s.name;
  out["file"] = s.file;
  out["path"] = {{"length_m", model.object_path().length_m()},
                 {"rotation_deg", model.object_path().rotation_rad() * 180 / M_PI},
                 {"waypoints", s.path.waypoints.size()}};
  out["contact"] = {{"friction_coefficient", s.contact.friction_coefficient},
                    {"grasp_force_N", s.contact.grasp_force_N},
                    {"penetration_m", s.contact.penetration_m},
                    {"normal_force_N", {s.contact.normal_force_min_N, s.contact.normal_force_max_N}}};
  const scenario::GraspControlSettings& gc = s.grasp_control;
  out["grasp_control"] = {{"law", gc.law == scenario::GraspControlLaw::paper ? "paper" : "regulated"},
                          {"bandwidth_hz", gc.bandwidth_hz},
                          {"correction_limit_m", gc.correction_limit_m},
                          {"rate_limit_m_s", gc.rate_limit_m_s},
                          {"settle_tolerance_N", gc.settle_tolerance_N}};
  nlohmann::json robots = nlohmann::json::array();
  for (int r = 0; r < 2; ++r) {
    const RobotKinematics& rk = model.robot(r);
    double min_manip = INFINITY, max_cond = 0, s_manip = 0;
    std::array<double, 6> lo, hi;
    lo.fill(INFINITY);
    hi.fill(-INFINITY);
    for (const auto& [si, q] : model.walk()) {
      const Mat66 J = rk.jacobian_world(q[r]);
      const double manip = std::sqrt(std::max(0.0, (J * J.transpose()).determinant()));
      if (manip < min_manip) min_manip = manip, s_manip = si;
      max_cond = std::max(max_cond, rk.condition_number(q[r]));
      for (int j = 0; j < 6; ++j) lo[j] = std::min(lo[j], q[r][j]), hi[j] = std::max(hi[j], q[r][j]);
    }
    nlohmann::json joints = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) {
      const auto& jd = s.robots[r].robot.joints[j];
      const double span = jd.limits.upper_rad - jd.limits.lower_rad;
      joints.push_back({{"name", jd.name},
                        {"min_rad", lo[j]},
                        {"max_rad", hi[j]},
                        {"limits_rad", {jd.limits.lower_rad, jd.limits.upper_rad}},
                        {"range_used_percent", 100 * (hi[j] - lo[j]) / span}});
    }
    robots.push_back({{"name", s.robots[r].name},
                      {"reachable", true},
                      {"min_manipulability", min_manip},
                      {"min_manipulability_at_s", s_manip},
                      {"max_condition_number", max_cond},
                      {"condition_limit", s.planner.condition_limit},
                      {"joints", joints}});
  }
  out["robots"] = robots;
  return out;
}

std::string format_check_report(const nlohmann::json& r) {
  std::string t;
  char line[256];
  std::snprintf(line, sizeof line, "scenario %s (%s): OK\n", r["scenario"].get<std::string>().c_str(),
                r["file"].get<std::string>().c_str());
  t += line;
  std::snprintf(line, sizeof line, "  path: %zu waypoints, length %.3f m, rotation %.1f deg\n",
                r["path"]["waypoints"].get<std::size_t>(), r["path"]["length_m"].get<double>(),
                r["path"]["rotation_deg"].get<double>());
  t += line;
  const auto& c = r["contact"];
  std::snprintf(
      line, sizeof line, "  contact: mu %.3f, grasp force %.1f N (penetration %.1f mm), normal force %.0f..%.0f N\n",
      c["friction_coefficient"].get<double>(), c["grasp_force_N"].get<double>(), 1e3 * c["penetration_m"].get<double>(),
      c["normal_force_N"][0].get<double>(), c["normal_force_N"][1].get<double>());
  t += line;
  const auto& g = r["grasp_control"];
  if (g["law"] == "paper")
    t += "  grasp control: paper (constant virtual penetration)\n";
  else {
    std::snprintf(line, sizeof line,
                  "  grasp control: regulated towards the planned f_N (%.1f Hz, correction within %.0f mm, at most "
                  "%.2f m/s; the press ends within %.1f N)\n",
                  g["bandwidth_hz"].get<double>(), 1e3 * g["correction_limit_m"].get<double>(),
                  g["rate_limit_m_s"].get<double>(), g["settle_tolerance_N"].get<double>());
    t += line;
  }
  for (const auto& rb : r["robots"]) {
    std::snprintf(line, sizeof line,
                  "  robot %s: reachable along the whole path; min manipulability %.4f at s = %.3f, max condition "
                  "number %.1f (limit %.0f)\n",
                  rb["name"].get<std::string>().c_str(), rb["min_manipulability"].get<double>(),
                  rb["min_manipulability_at_s"].get<double>(), rb["max_condition_number"].get<double>(),
                  rb["condition_limit"].get<double>());
    t += line;
    for (const auto& j : rb["joints"]) {
      std::snprintf(
          line, sizeof line, "    %-10s %8.3f .. %8.3f rad  (limits %7.3f .. %7.3f, %5.1f %% of the range used)\n",
          j["name"].get<std::string>().c_str(), j["min_rad"].get<double>(), j["max_rad"].get<double>(),
          j["limits_rad"][0].get<double>(), j["limits_rad"][1].get<double>(), j["range_used_percent"].get<double>());
      t += line;
    }
  }
  return t;
}

}  // namespace cograsp::task
