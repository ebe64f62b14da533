#include "planner_host/planner/joint_check_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <Eigen/SVD>
#include "planner_host/planner/joint_problem.hpp"

namespace cograsp::planner {
namespace {

constexpr int kSamples = 1000;  // along s, as `check` of a grasp walks its path

// Yoshikawa's manipulability √det(J Jᵀ) of a 6 x n Jacobian, for n < 6 the volume √det(Jᵀ J) its
// columns span, and its condition number σ_max / σ_min over its min(6, n) singular values.
struct Dexterity {
  double manipulability, condition_number;
};
Dexterity dexterity(const robot::Jacobian6xN& J) {
  const Eigen::MatrixXd G = J.cols() >= 6 ? Eigen::MatrixXd(J * J.transpose()) : Eigen::MatrixXd(J.transpose() * J);
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  const double smallest = sigma(sigma.size() - 1);
  return {std::sqrt(std::max(0.0, G.determinant())), smallest > 0 ? sigma(0) / smallest : INFINITY};
}

}  // namespace

nlohmann::json joint_check_report(const scenario::JointScenario& s) {
  const JointPath path(s);
  const robot::AnyChain chain(s.robot.with_contact_tool(), robot::DriveModel::rigid_bodies);
  const int n = s.robot.joints();
  std::vector<double> lo(n, INFINITY), hi(n, -INFINITY), leaves_at(n, -1);
  double length = 0, max_cond = 0, min_manip = INFINITY, s_manip = 0;
  robot::ChainVector prev{};
  for (int i = 0; i <= kSamples; ++i) {
    const double si = static_cast<double>(i) / kSamples;
    const robot::ChainVector q = path.at(si).q;
    double step = 0;
    for (int j = 0; j < n; ++j) {
      lo[j] = std::min(lo[j], q[j]), hi[j] = std::max(hi[j], q[j]);
      const auto& l = s.robot.robot.joints[j].limits;
      if (leaves_at[j] < 0 && (q[j] < l.lower_rad || q[j] > l.upper_rad)) leaves_at[j] = si;
      step += i > 0 ? (q[j] - prev[j]) * (q[j] - prev[j]) : 0.0;
    }
    length += std::sqrt(step);
    const Dexterity d = dexterity(chain.jacobian(q));  // rotating to the world changes neither
    if (d.manipulability < min_manip) min_manip = d.manipulability, s_manip = si;
    max_cond = std::max(max_cond, d.condition_number);
    prev = q;
  }
  nlohmann::json joints = nlohmann::json::array();
  bool ok = true;
  for (int j = 0; j < n; ++j) {
    const auto& jd = s.robot.robot.joints[j];
    const double span = jd.limits.upper_rad - jd.limits.lower_rad;
    ok = ok && leaves_at[j] < 0;
    const scenario::JointLimits& lim = s.robot.limits;
    const auto limit = [&](int kind, double value) {
      return nlohmann::json{{"value", kind == 3 && !lim.has_torque ? nlohmann::json(nullptr) : nlohmann::json(value)},
                            {"source", lim.source[kind][j]}};
    };
    joints.push_back(
        {{"name", jd.name},
         {"limits",
          {{"velocity_rad_s", limit(0, lim.velocity_rad_s[j])},
           {"acceleration_rad_s2", limit(1, lim.acceleration_rad_s2[j])},
           {"jerk_rad_s3", limit(2, lim.jerk_rad_s3[j])},
           {"torque_N_m", limit(3, lim.torque_N_m[j])}}},
         {"min_rad", lo[j]},
         {"max_rad", hi[j]},
         {"limits_rad", {jd.limits.lower_rad, jd.limits.upper_rad}},
         {"range_used_percent", 100 * (hi[j] - lo[j]) / span},
         {"leaves_its_range_at_s", leaves_at[j] < 0 ? nlohmann::json(nullptr) : nlohmann::json(leaves_at[j])}});
  }
  return {
      {"scenario", s.name},
      {"file", s.file},
      {"mode", "joint_space"},
      {"ok", ok},
      {"path",
       {{"waypoints", s.waypoints_rad.size()},
        {"interpolation", s.interpolation},
        {"length_rad", length},
        {"knots", path.knots_used()},
        {"fit_tolerance_rad", s.fit_tolerance_rad > 0 ? nlohmann::json(s.fit_tolerance_rad) : nlohmann::json(nullptr)},
        {"fit_deviation_rad", path.deviation_rad()}}},
      {"robot",
       {{"name", s.robot.name},
        {"min_manipulability", min_manip},
        {"min_manipulability_at_s", s_manip},
        {"max_condition_number", max_cond},
        {"joints", joints}}}};
}

std::string format_joint_check_report(const nlohmann::json& r) {
  std::string t;
  char line[256];
  std::snprintf(line, sizeof line, "scenario %s (%s, joint space): %s\n", r["scenario"].get<std::string>().c_str(),
                r["file"].get<std::string>().c_str(), r["ok"].get<bool>() ? "OK" : "FAIL: a joint leaves its range");
  t += line;
  std::snprintf(line, sizeof line, "  path: %zu waypoints, %s, length %.3f rad in joint space\n",
                r["path"]["waypoints"].get<std::size_t>(), r["path"]["interpolation"].get<std::string>().c_str(),
                r["path"]["length_rad"].get<double>());
  t += line;
  if (!r["path"]["fit_tolerance_rad"].is_null()) {
    std::snprintf(line, sizeof line, "  fit: %zu of the %zu waypoints as knots, within %.3g rad of every one (%.3g)\n",
                  r["path"]["knots"].get<std::size_t>(), r["path"]["waypoints"].get<std::size_t>(),
                  r["path"]["fit_tolerance_rad"].get<double>(), r["path"]["fit_deviation_rad"].get<double>());
    t += line;
  }
  const auto& rb = r["robot"];
  std::snprintf(line, sizeof line, "  robot %s: min manipulability %.4f at s = %.3f, max condition number %.1f\n",
                rb["name"].get<std::string>().c_str(), rb["min_manipulability"].get<double>(),
                rb["min_manipulability_at_s"].get<double>(), rb["max_condition_number"].get<double>());
  t += line;
  for (const auto& j : rb["joints"]) {
    std::snprintf(line, sizeof line,
                  "    %-10s %8.3f .. %8.3f rad  (limits %7.3f .. %7.3f, %5.1f %% of the range used)%s\n",
                  j["name"].get<std::string>().c_str(), j["min_rad"].get<double>(), j["max_rad"].get<double>(),
                  j["limits_rad"][0].get<double>(), j["limits_rad"][1].get<double>(),
                  j["range_used_percent"].get<double>(), j["leaves_its_range_at_s"].is_null() ? "" : "  LEAVES IT");
    t += line;
    // Each limit with where it came from.
    for (const auto& [key, unit] : {std::pair{"velocity_rad_s", "rad/s"}, std::pair{"acceleration_rad_s2", "rad/s^2"},
                                    std::pair{"jerk_rad_s3", "rad/s^3"}, std::pair{"torque_N_m", "N m"}}) {
      const auto& l = j["limits"][key];
      if (l["value"].is_null())
        std::snprintf(line, sizeof line, "      %-20s unlimited (%s)\n", key, l["source"].get<std::string>().c_str());
      else
        std::snprintf(line, sizeof line, "      %-20s %10.6g %-7s from %s\n", key, l["value"].get<double>(), unit,
                      l["source"].get<std::string>().c_str());
      t += line;
    }
  }
  return t;
}

std::vector<std::string> joint_range_warnings(const nlohmann::json& report) {
  std::vector<std::string> out;
  for (const auto& j : report["robot"]["joints"]) {
    if (j["leaves_its_range_at_s"].is_null()) continue;
    char line[256];
    std::snprintf(line, sizeof line, "%s goes %.3f .. %.3f rad, beyond its limits %.3f .. %.3f, first at s = %.3f",
                  j["name"].get<std::string>().c_str(), j["min_rad"].get<double>(), j["max_rad"].get<double>(),
                  j["limits_rad"][0].get<double>(), j["limits_rad"][1].get<double>(),
                  j["leaves_its_range_at_s"].get<double>());
    out.emplace_back(line);
  }
  return out;
}

}  // namespace cograsp::planner
