#include "planner_host/planner/verify.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "firmware/model/rnea.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/problem.hpp"

namespace cograsp::planner {
namespace {

// k-th time derivative of a sampled signal by central differences (one-sided at the ends).
std::vector<double> differentiate(const std::vector<double>& x, double dt) {
  const std::size_t n = x.size();
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0)
      d[i] = (x[1] - x[0]) / dt;
    else if (i + 1 == n)
      d[i] = (x[n - 1] - x[n - 2]) / dt;
    else
      d[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
  }
  return d;
}

class Uses {
 public:
  void add(const std::string& what, double value, double limit, double t) {
    const double r = limit > 0 ? std::abs(value) / limit : (value != 0 ? INFINITY : 0.0);
    LimitUse& u = map_[what];
    u.constraint = what;
    if (r > u.worst) u.worst = r, u.at_t = t;
  }
  VerifyReport report() const {
    VerifyReport r;
    for (const auto& [k, u] : map_) r.uses.push_back(u), r.worst = std::max(r.worst, u.worst);
    return r;
  }

 private:
  std::map<std::string, LimitUse> map_;
};

// The motor characteristic as plan.json records it.
TorqueCurve torque_curve(const nlohmann::json& j) {
  return {j["torque_speed_rad_s"].get<std::vector<double>>(), j["torque_N_m"].get<std::vector<double>>()};
}

}  // namespace

VerifyReport verify_plan(const std::string& dir) {
  const PlanDirectory pd = read_plan_directory(dir);
  const nlohmann::json& plan = pd.plan;
  const Trajectory& csv = pd.trajectory;
  if (csv.samples() < 5) throw io::input_error(csv.file, 0, "", "too few samples to differentiate");
  const double dt = pd.period_s;
  const auto& joints = plan.at("limits").at("joints");
  const double jerk_scale = plan.value("jerk_scale", 1.0);
  const int R = static_cast<int>(joints.size()) / 6;
  const std::size_t n = csv.samples();
  auto col = [&](const std::string& name) { return csv.column(name); };
  const std::vector<double> t = col("t"), s = col("s");

  // The robots' chains and the object, from the scenario the plan was made for.
  const PlanScenario scene(pd.scenario_file());
  const scenario::Scenario* grasp = scene.grasp();
  const task::TaskModel* model = scene.task_model();
  const math::Vec3 gravity = scene.gravity_m_s2();

  // The object's wrench h_S from its motion in time (17), distributed (19)–(22).
  std::vector<std::array<task::Vec6, 2>> h(n);
  if (grasp) {
    std::vector<math::Vec3> r(n);
    std::vector<math::Mat3> Rm(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = model->object_path().kinematics(s[i]);
      r[i] = k.r, Rm[i] = k.R;
    }
    std::vector<math::Vec3> w(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
      w[i] = num::scale(1.0 / ((b - a) * dt), math::log_so3(num::mul<double>(Rm[b], num::transpose(Rm[a]))));
    }
    Eigen::Matrix3d Ib;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Ib(i, j) = grasp->object.inertia_kg_m2.m[i][j];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
      const double span = (b - a) * dt;
      math::Vec3 acc{};
      if (i > 0 && i + 1 < n) acc = num::scale(1.0 / (dt * dt), r[i + 1] - num::scale(2.0, r[i]) + r[i - 1]);
      const math::Vec3 dw = num::scale(1.0 / span, w[b] - w[a]);
      Eigen::Matrix3d Rr;
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) Rr(x, y) = Rm[i].m[x][y];
      const Eigen::Matrix3d Theta = Rr * Ib * Rr.transpose();
      const Eigen::Vector3d we(w[i].x, w[i].y, w[i].z), dwe(dw.x, dw.y, dw.z);
      task::Vec6 hS;
      hS << grasp->object.mass_kg * Eigen::Vector3d(acc.x - gravity.x, acc.y - gravity.y, acc.z - gravity.z),
          Theta * dwe + we.cross(Theta * we);
      std::array<Eigen::Vector3d, 2> rSE;
      for (int q = 0; q < 2; ++q) {
        const math::Vec3 v = Rm[i] * grasp->object.grasps[q].r_SE_m;
        rSE[q] = {v.x, v.y, v.z};
      }
      const auto d = task::distribute(hS, rSE[0], rSE[1]);
      const auto in = task::internal_wrenches(grasp->contact.grasp_force_N * (rSE[0] - rSE[1]).normalized(),
                                              Eigen::Vector3d::Zero(), rSE[0], rSE[1]);
      h[i] = {d[0] + in[0], d[1] + in[1]};
    }
  }

  Uses uses;
  std::vector<double> power(n, 0.0);
  for (int rb = 0; rb < R; ++rb) {
    const task::RobotKinematics& rk = scene.robot(rb);
    const std::string who = "robot '" + joints[6 * rb]["robot"].get<std::string>() + "'";
    std::array<std::vector<double>, 6> q, qd, qdd, qddd;
    for (int j = 0; j < 6; ++j) {
      // Appended piece by piece: GCC 12 reports a false -Wrestrict for chained string operator+.
      std::string name = "r";
      name.append(std::to_string(rb + 1)).append("_q").append(std::to_string(j + 1));
      q[j] = col(name);
      qd[j] = differentiate(q[j], dt);
      qdd[j] = differentiate(qd[j], dt);
      qddd[j] = differentiate(qdd[j], dt);
    }
    const auto& base = rk.setup().base_in_world;
    const math::Vec3 g_base = num::transpose_times(base.rotation, gravity);
    for (std::size_t i = 0; i < n; ++i) {
      model::RneaInput<task::Q, 6> in{};
      for (int j = 0; j < 6; ++j) in.q[j] = q[j][i], in.qd[j] = qd[j][i], in.qdd[j] = qdd[j][i];
      in.gravity = g_base;
      if (grasp) {
        const scenario::Pose tool = rk.tool_in_world(in.q);
        const math::Vec3 f{h[i][rb](0), h[i][rb](1), h[i][rb](2)}, m{h[i][rb](3), h[i][rb](4), h[i][rb](5)};
        in.tool_wrench = {num::transpose_times(tool.rotation, f), num::transpose_times(tool.rotation, m)};
        const math::Mat3 RE = num::mul<double>(model->object_path().kinematics(s[i]).R, grasp->object.grasps[rb].R_SE);
        const double fN = -(RE.m[0][0] * f.x + RE.m[1][0] * f.y + RE.m[2][0] * f.z);
        const double fT1 = RE.m[0][1] * f.x + RE.m[1][1] * f.y + RE.m[2][1] * f.z;
        const double fT2 = RE.m[0][2] * f.x + RE.m[1][2] * f.y + RE.m[2][2] * f.z;
        const double lo = grasp->contact.normal_force_min_N, hi = grasp->contact.normal_force_max_N;
        uses.add("normal force at the contact of " + who, fN - 0.5 * (lo + hi), 0.5 * (hi - lo), t[i]);
        uses.add("friction cone at the contact of " + who, std::hypot(fT1, fT2),
                 grasp->contact.friction_coefficient * std::max(fN, 0.0), t[i]);
      }
      task::Vec6d tau{};
      model::rnea(rk.chain(), in, tau);
      for (int j = 0; j < 6; ++j) {
        const auto& jl = joints[6 * rb + j];
        const std::string name = who + " " + jl["joint"].get<std::string>();
        uses.add("velocity of " + name, qd[j][i], jl["velocity_rad_s"], t[i]);
        uses.add("acceleration of " + name, qdd[j][i], jl["acceleration_rad_s2"], t[i]);
        // Third differences are unreliable over the first and last two samples.
        // The scenario's jerk limit: a plan made with --jerk-scale is held against the real one.
        if (i >= 2 && i + 2 < n)
          uses.add("jerk of " + name, qddd[j][i], jl["jerk_rad_s3"].get<double>() / jerk_scale, t[i]);
        uses.add("torque of " + name, tau[j], torque_curve(jl).at(qd[j][i]), t[i]);
        power[i] += tau[j] * qd[j][i];
      }
    }
  }
  const auto& pw = plan.at("limits").at("power_W");
  if (!pw.is_null())
    for (std::size_t i = 0; i < n; ++i)
      uses.add("power of all robots", power[i], power[i] >= 0 ? pw[1].get<double>() : -pw[0].get<double>(), t[i]);
  return uses.report();
}

std::string format_verify_report(const VerifyReport& r) {
  std::string out;
  char line[256];
  for (const LimitUse& u : r.uses) {
    std::snprintf(line, sizeof line, "  %-55s %7.3f  (t = %.4f s)%s\n", u.constraint.c_str(), u.worst, u.at_t,
                  u.worst > 1.01 ? "  EXCEEDED" : "");
    out += line;
  }
  std::snprintf(line, sizeof line, "worst use of a limit: %.4f -> %s\n", r.worst,
                r.passed() ? "PASS" : "FAIL (> 1.01)");
  return out + line;
}

}  // namespace cograsp::planner
