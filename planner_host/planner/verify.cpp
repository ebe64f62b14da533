#include "planner_host/planner/verify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "firmware/model/kinematics.hpp"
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

// The motor characteristic as plan.json records it (checked by check_limits).
TorqueCurve torque_curve(const nlohmann::json& j) {
  return {j["torque_speed_rad_s"].get<std::vector<double>>(), j["torque_N_m"].get<std::vector<double>>()};
}

// plan.json's limits before anything is computed with them: one named entry of positive numbers per joint
// of the scenario's robots, torque curves of matching lengths, a power band around zero, a positive
// jerk scale. Errors name the key.
void check_limits(const nlohmann::json& plan, const std::string& file, int scenario_joints) {
  auto fail = [&](const std::string& key, const std::string& what) { throw io::input_error(file, 0, key, what); };
  auto positive_number = [](const nlohmann::json& x) {
    return x.is_number() && x.get<double>() > 0 && std::isfinite(x.get<double>());
  };
  if (!plan.contains("limits") || !plan["limits"].contains("joints") || !plan["limits"]["joints"].is_array())
    fail("limits.joints", "missing (a list of the joints' limits)");
  const nlohmann::json& limits = plan["limits"];
  const nlohmann::json& joints = limits["joints"];
  if (joints.size() != static_cast<std::size_t>(scenario_joints))
    fail("limits.joints", "has " + std::to_string(joints.size()) + " entries, the scenario's robots have " +
                              std::to_string(scenario_joints) + " joints");
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::string at = "limits.joints[" + std::to_string(k) + "]";
    const nlohmann::json& l = joints[k];
    for (const char* key : {"robot", "joint"})
      if (!l.contains(key) || !l[key].is_string()) fail(at + "." + key, "must be a name (a string)");
    for (const char* key : {"velocity_rad_s", "acceleration_rad_s2", "jerk_rad_s3"})
      if (!l.contains(key) || !positive_number(l[key])) fail(at + "." + key, "must be a positive number");
    for (const char* key : {"torque_speed_rad_s", "torque_N_m"})
      if (!l.contains(key) || !l[key].is_array()) fail(at + "." + key, "must be a list of numbers");
    try {
      (void)torque_curve(l);
    } catch (const std::exception& e) {
      fail(at + ".torque_speed_rad_s", e.what());
    }
  }
  if (limits.contains("power_W") && !limits["power_W"].is_null()) {
    const nlohmann::json& pw = limits["power_W"];
    if (!(pw.is_array() && pw.size() == 2 && pw[0].is_number() && pw[1].is_number() && pw[0].get<double>() < 0 &&
          pw[1].get<double>() > 0))
      fail("limits.power_W", "must be null or [min < 0, max > 0] in W");
  }
  if (plan.contains("jerk_scale") && !positive_number(plan["jerk_scale"]))
    fail("jerk_scale", "must be a positive number");
}

// A plan's trajectory and what it is held against: its limits and the scenario it was made for.
struct PlanUnderCheck {
  const nlohmann::json& joints;  // plan.json's joint limits
  double dt, jerk_scale;
  std::size_t n;
  std::vector<double> t, s;
  const PlanScenario& scene;
  const scenario::Scenario* grasp;  // null in joint-space mode
  const task::TaskModel* model;
  math::Vec3 gravity;
  std::vector<std::array<task::Vec6, 2>> h;  // each robot's tool wrench on the object, per sample
};

// The object's wrench h_S from its motion in time (17), distributed to the contacts (19)–(22) with
// the grasp's internal force: the wrench each robot's tool exerts, at every sample.
std::vector<std::array<task::Vec6, 2>> contact_wrenches(const PlanUnderCheck& c) {
  const scenario::Scenario& grasp = *c.grasp;
  const std::size_t n = c.n;
  const double dt = c.dt;
  std::vector<math::Vec3> r(n);
  std::vector<math::Mat3> Rm(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = c.model->object_path().kinematics(c.s[i]);
    r[i] = k.r, Rm[i] = k.R;
  }
  std::vector<math::Vec3> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    w[i] = num::scale(1.0 / ((b - a) * dt), math::log_so3(num::mul<double>(Rm[b], num::transpose(Rm[a]))));
  }
  Eigen::Matrix3d Ib;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ib(i, j) = grasp.object.inertia_kg_m2.m[i][j];
  std::vector<std::array<task::Vec6, 2>> h(n);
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
    const math::Vec3& g = c.gravity;
    task::Vec6 hS;
    hS << grasp.object.mass_kg * Eigen::Vector3d(acc.x - g.x, acc.y - g.y, acc.z - g.z),
        Theta * dwe + we.cross(Theta * we);
    std::array<Eigen::Vector3d, 2> rSE;
    for (int q = 0; q < 2; ++q) {
      const math::Vec3 v = Rm[i] * grasp.object.grasps[q].r_SE_m;
      rSE[q] = {v.x, v.y, v.z};
    }
    const auto d = task::distribute(hS, rSE[0], rSE[1]);
    const auto in = task::internal_wrenches(grasp.contact.grasp_force_N * (rSE[0] - rSE[1]).normalized(),
                                            Eigen::Vector3d::Zero(), rSE[0], rSE[1]);
    h[i] = {d[0] + in[0], d[1] + in[1]};
  }
  return h;
}

// One robot's joint trajectory and its first three time derivatives by differences.
struct JointSeries {
  std::vector<std::vector<double>> q, qd, qdd, qddd;  // per joint
};
JointSeries joint_series(const Trajectory& csv, int rb, int joints, double dt) {
  JointSeries x;
  x.q.resize(joints), x.qd.resize(joints), x.qdd.resize(joints), x.qddd.resize(joints);
  for (int j = 0; j < joints; ++j) {
    // Appended piece by piece: GCC 12 reports a false -Wrestrict for chained string operator+.
    std::string name = "r";
    name.append(std::to_string(rb + 1)).append("_q").append(std::to_string(j + 1));
    x.q[j] = csv.column(name);
    x.qd[j] = differentiate(x.q[j], dt);
    x.qdd[j] = differentiate(x.qd[j], dt);
    x.qddd[j] = differentiate(x.qdd[j], dt);
  }
  return x;
}

// Robot rb's contact force f (world) at sample i against the normal-force band and the cone.
void check_contact(const PlanUnderCheck& c, int rb, std::size_t i, const math::Vec3& f, const std::string& who,
                   Uses& uses) {
  const scenario::Scenario& grasp = *c.grasp;
  const math::Mat3 RE = num::mul<double>(c.model->object_path().kinematics(c.s[i]).R, grasp.object.grasps[rb].R_SE);
  const double fN = -(RE.m[0][0] * f.x + RE.m[1][0] * f.y + RE.m[2][0] * f.z);
  const double fT1 = RE.m[0][1] * f.x + RE.m[1][1] * f.y + RE.m[2][1] * f.z;
  const double fT2 = RE.m[0][2] * f.x + RE.m[1][2] * f.y + RE.m[2][2] * f.z;
  const double lo = grasp.contact.normal_force_min_N, hi = grasp.contact.normal_force_max_N;
  uses.add("normal force at the contact of " + who, fN - 0.5 * (lo + hi), 0.5 * (hi - lo), c.t[i]);
  uses.add("friction cone at the contact of " + who, std::hypot(fT1, fT2),
           grasp.contact.friction_coefficient * std::max(fN, 0.0), c.t[i]);
}

// The most that a rounding of each joint's q column can add to its third-difference jerk: r / Δt³,
// with r the column's text rounding or the double's own (2^-52 of |q|), whichever is larger.
std::vector<double> jerk_rounding(const Trajectory& csv, const JointSeries& x, int rb, double dt) {
  std::vector<double> noise(x.q.size());
  for (std::size_t j = 0; j < x.q.size(); ++j) {
    std::string name = "r";
    name.append(std::to_string(rb + 1)).append("_q").append(std::to_string(j + 1));
    double q_max = 0;
    for (const double q : x.q[j]) q_max = std::max(q_max, std::abs(q));
    const double r = std::max(csv.rounding[csv.column_index(name)], q_max * 0x1p-52);
    noise[j] = r / (dt * dt * dt);
  }
  return noise;
}

// The plan's own q̇, q̈, q⃛ columns, which the table compiler reads, against the same limits: an
// edited or corrupted column is caught even where q itself is right.
void check_written_columns(const PlanUnderCheck& c, const Trajectory& csv, int rb, const std::string& who, Uses& uses) {
  const int n = c.scene.setup(rb).joints();
  for (int j = 0; j < n; ++j) {
    const auto& jl = c.joints[n * rb + j];
    const std::string name = who + " " + jl["joint"].get<std::string>();
    const double limits[3] = {jl["velocity_rad_s"].get<double>(), jl["acceleration_rad_s2"].get<double>(),
                              jl["jerk_rad_s3"].get<double>() / c.jerk_scale};
    const char* columns[3] = {"_qd", "_qdd", "_qddd"};
    const char* what[3] = {"velocity of ", "acceleration of ", "jerk of "};
    for (int k = 0; k < 3; ++k) {
      std::string column = "r";
      column.append(std::to_string(rb + 1)).append(columns[k]).append(std::to_string(j + 1));
      const std::vector<double> v = csv.column(column);
      const std::string constraint = what[k] + name + " (as written, column " + column + ")";
      for (std::size_t i = 0; i < c.n; ++i) uses.add(constraint, v[i], limits[k], c.t[i]);
    }
  }
}

// Robot rb at every sample: its contact, and per joint velocity, acceleration, jerk and the torque
// (RNEA with the tool's wrench) under its speed-dependent limit; its power added to `power`.
void check_robot(const PlanUnderCheck& c, const Trajectory& csv, int rb, Uses& uses, std::vector<double>& power,
                 VerifyReport& report) {
  const scenario::RobotSetup& setup = c.scene.setup(rb);
  const robot::AnyChain& chain = c.scene.chain(rb);
  const int n = setup.joints();  // every robot of a scenario has as many
  const std::string who = "robot '" + c.joints[n * rb]["robot"].get<std::string>() + "'";
  const JointSeries x = joint_series(csv, rb, n, c.dt);
  const std::vector<double> noise = jerk_rounding(csv, x, rb, c.dt);
  for (int j = 0; j < n; ++j) {
    const double limit = c.joints[n * rb + j]["jerk_rad_s3"].get<double>() / c.jerk_scale;
    report.jerk_rounding_rad_s3 = std::max(report.jerk_rounding_rad_s3, noise[j]);
    report.jerk_rounding_of_limit = std::max(report.jerk_rounding_of_limit, noise[j] / limit);
  }
  check_written_columns(c, csv, rb, who, uses);
  const auto& base = setup.base_in_world;
  const math::Vec3 g_base = num::transpose_times(base.rotation, c.gravity);
  for (std::size_t i = 0; i < c.n; ++i) {
    robot::ChainVector q{}, qd{}, qdd{};
    for (int j = 0; j < n; ++j) q[j] = x.q[j][i], qd[j] = x.qd[j][i], qdd[j] = x.qdd[j][i];
    model::ToolWrench<task::Q> wrench{math::Vec3::zero(), math::Vec3::zero()};
    if (c.grasp) {
      const scenario::Pose tool = model::compose(base, chain.tool_pose(q));
      const task::Vec6& hr = c.h[i][rb];
      const math::Vec3 f{hr(0), hr(1), hr(2)}, m{hr(3), hr(4), hr(5)};
      wrench = {num::transpose_times(tool.rotation, f), num::transpose_times(tool.rotation, m)};
      check_contact(c, rb, i, f, who, uses);
    }
    const robot::ChainVector tau = chain.inverse_dynamics(q, qd, qdd, g_base, wrench);
    for (int j = 0; j < n; ++j) {
      const auto& jl = c.joints[n * rb + j];
      const std::string name = who + " " + jl["joint"].get<std::string>();
      const auto& range = setup.robot.joints[j].limits;  // the URDF's, as the scenario loaded it
      uses.add("range of " + name, x.q[j][i] - 0.5 * (range.lower_rad + range.upper_rad),
               0.5 * (range.upper_rad - range.lower_rad), c.t[i]);
      uses.add("velocity of " + name, x.qd[j][i], jl["velocity_rad_s"], c.t[i]);
      uses.add("acceleration of " + name, x.qdd[j][i], jl["acceleration_rad_s2"], c.t[i]);
      // Third differences are unreliable over the first and last two samples. The scenario's jerk
      // limit: a plan made with --jerk-scale is held against the real one.
      if (i >= 2 && i + 2 < c.n)
        uses.add("jerk of " + name, std::max(0.0, std::abs(x.qddd[j][i]) - noise[j]),
                 jl["jerk_rad_s3"].get<double>() / c.jerk_scale, c.t[i]);
      uses.add("torque of " + name, tau[j], torque_curve(jl).at(x.qd[j][i]), c.t[i]);
      power[i] += tau[j] * x.qd[j][i];
    }
  }
}

}  // namespace

VerifyReport verify_plan(const std::string& dir) {
  const PlanDirectory pd = read_plan_directory(dir);
  const nlohmann::json& plan = pd.plan;
  const Trajectory& csv = pd.trajectory;
  if (csv.samples() < 5) throw io::input_error(csv.file, 0, "", "too few samples to differentiate");
  const PlanScenario scene(pd);
  int scenario_joints = 0;
  for (int r = 0; r < scene.robots(); ++r) scenario_joints += scene.setup(r).joints();
  check_limits(plan, pd.dir + "/plan.json", scenario_joints);
  PlanUnderCheck c{plan.at("limits").at("joints"),
                   pd.period_s,
                   plan.value("jerk_scale", 1.0),
                   csv.samples(),
                   csv.column("t"),
                   csv.column("s"),
                   scene,
                   scene.grasp(),
                   scene.task_model(),
                   scene.gravity_m_s2(),
                   {}};
  if (c.grasp) c.h = contact_wrenches(c);
  Uses uses;
  std::vector<double> power(c.n, 0.0);
  const int R = scene.robots();
  VerifyReport rounding;
  for (int rb = 0; rb < R; ++rb) check_robot(c, csv, rb, uses, power, rounding);
  const auto& pw = plan.at("limits").at("power_W");
  if (!pw.is_null())
    for (std::size_t i = 0; i < c.n; ++i)
      uses.add("power of all robots", power[i], power[i] >= 0 ? pw[1].get<double>() : -pw[0].get<double>(), c.t[i]);
  VerifyReport r = uses.report();
  r.jerk_rounding_rad_s3 = rounding.jerk_rounding_rad_s3, r.jerk_rounding_of_limit = rounding.jerk_rounding_of_limit;
  r.jerk_scale = c.jerk_scale;
  return r;
}

std::string format_verify_report(const VerifyReport& r) {
  std::string out;
  char line[256];
  for (const LimitUse& u : r.uses) {
    std::snprintf(line, sizeof line, "  %-55s %7.3f  (t = %.4f s)%s\n", u.constraint.c_str(), u.worst, u.at_t,
                  u.worst > 1.01 ? "  EXCEEDED" : "");
    out += line;
  }
  std::snprintf(line, sizeof line,
                "jerk by third differences of q: the rounding of trajectory.csv adds at most %.3g rad/s^3 "
                "(%.3g %% of a jerk limit), taken off\n",
                r.jerk_rounding_rad_s3, 100 * r.jerk_rounding_of_limit);
  out += line;
  if (r.jerk_scale != 1) {
    std::snprintf(line, sizeof line,
                  "planned with the jerk limits x %.6g (--jerk-scale, plan.json): the jerks are judged against the "
                  "scenario's own limits\n",
                  r.jerk_scale);
    out += line;
  }
  std::snprintf(line, sizeof line, "worst use of a limit: %.4f -> %s\n", r.worst,
                r.passed() ? "PASS" : "FAIL (> 1.01)");
  return out + line;
}

nlohmann::json verify_report_json(const VerifyReport& r) {
  nlohmann::json uses = nlohmann::json::array();
  for (const LimitUse& u : r.uses) uses.push_back({{"constraint", u.constraint}, {"worst", u.worst}, {"at_t", u.at_t}});
  return {{"passed", r.passed()},
          {"worst", r.worst},
          {"uses", uses},
          {"jerk_rounding_rad_s3", r.jerk_rounding_rad_s3},
          {"jerk_rounding_of_limit", r.jerk_rounding_of_limit},
          {"jerk_scale", r.jerk_scale}};
}

}  // namespace cograsp::planner
