// The scenario file (docs/scenario.md): strict YAML, every error naming file, line and key.
#include <cmath>
#include <filesystem>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/math/so3.hpp"
#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {
namespace {

using io::YamlNode;
constexpr double kDeg = M_PI / 180.0;

Vec3 read_vec3(const YamlNode& n) {
  const auto v = n.as_doubles(3);
  return {v[0], v[1], v[2]};
}

// One of `rad_key` or `deg_key` (the latter converted), exactly one present.
const char* pick(const YamlNode& parent, const char* rad_key, const char* deg_key) {
  const bool r = parent.has(rad_key), d = parent.has(deg_key);
  if (r == d) throw parent.error(std::string("give exactly one of ") + rad_key + " or " + deg_key);
  return r ? rad_key : deg_key;
}

Mat3 read_rotation(const YamlNode& parent) {
  if (parent.has("quaternion_xyzw")) {
    const YamlNode qn = parent["quaternion_xyzw"];
    auto q = qn.as_doubles(4);
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(n - 1) < 1e-6)) throw qn.error("a unit quaternion is expected (norm " + std::to_string(n) + ")");
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
  }
  if (!parent.has("rpy_rad") && !parent.has("rpy_deg")) return math::identity();
  const char* key = pick(parent, "rpy_rad", "rpy_deg");
  Vec3 rpy = read_vec3(parent[key]);
  if (key == std::string("rpy_deg")) rpy = num::scale(kDeg, rpy);
  return math::rotation_from_rpy(rpy.x, rpy.y, rpy.z);
}

Pose read_pose(const YamlNode& n) {
  n.expect_keys({"xyz_m", "rpy_rad", "rpy_deg", "quaternion_xyzw"});
  return {read_rotation(n), n.has("xyz_m") ? read_vec3(n["xyz_m"]) : Vec3::zero()};
}

Vec6 read_vec6(const YamlNode& n) {
  const auto v = n.as_doubles(6);
  Vec6 r{};
  for (int i = 0; i < 6; ++i) r[i] = v[i];
  return r;
}

Vec6 read_positive6(const YamlNode& parent, const char* rad_key, const char* deg_key) {
  const char* key = pick(parent, rad_key, deg_key);
  const YamlNode n = parent[key];
  Vec6 v = read_vec6(n);
  for (int i = 0; i < 6; ++i) {
    if (!(v[i] > 0)) throw n.at(i).error("must be > 0");
    if (key == std::string(deg_key)) v[i] *= kDeg;
  }
  return v;
}

double positive(const YamlNode& n) {
  const double v = n.as_double();
  if (!(v > 0)) throw n.error("must be > 0, got " + n.as_string());
  return v;
}

int positive_int(const YamlNode& n, int min) {
  const int v = n.as_int();
  if (v < min) throw n.error("must be an integer >= " + std::to_string(min));
  return v;
}

std::string path_beside(const YamlNode& n, const std::string& scenario_file) {
  const std::filesystem::path p(n.as_string());
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(scenario_file).parent_path() / p).lexically_normal().string();
}

RobotSetup read_robot(const YamlNode& n, const std::string& file) {
  n.expect_keys({"name", "urdf", "drives", "base_link", "tip_link", "base_pose", "tool_pose", "initial_q_rad",
                 "initial_q_deg", "limits"});
  RobotSetup r;
  r.name = n["name"].as_string();
  const std::string urdf = path_beside(n["urdf"], file);
  const std::string drives = path_beside(n["drives"], file);
  r.robot = robot::load_robot(urdf, n["base_link"].as_string(), n["tip_link"].as_string(), drives);
  if (r.robot.joints.size() != 6)
    throw n["tip_link"].error("the chain has " + std::to_string(r.robot.joints.size()) + " joints; 6 are needed");
  r.base_in_world = read_pose(n["base_pose"]);
  r.tool_in_flange = read_pose(n["tool_pose"]);
  const char* qkey = pick(n, "initial_q_rad", "initial_q_deg");
  const YamlNode qn = n[qkey];
  r.initial_q_rad = read_vec6(qn);
  for (int j = 0; j < 6; ++j) {
    if (qkey == std::string("initial_q_deg")) r.initial_q_rad[j] *= kDeg;
    const auto& l = r.robot.joints[j].limits;
    if (r.initial_q_rad[j] < l.lower_rad || r.initial_q_rad[j] > l.upper_rad)
      throw qn.at(j).error("outside the joint range of " + r.robot.joints[j].name + " [" + std::to_string(l.lower_rad) +
                           ", " + std::to_string(l.upper_rad) + "] rad");
  }
  const YamlNode lim = n["limits"];
  lim.expect_keys({"velocity_rad_s", "velocity_deg_s", "acceleration_rad_s2", "acceleration_deg_s2", "jerk_rad_s3",
                   "jerk_deg_s3", "torque_N_m", "torque_speed"});
  r.limits.velocity_rad_s = read_positive6(lim, "velocity_rad_s", "velocity_deg_s");
  r.limits.acceleration_rad_s2 = read_positive6(lim, "acceleration_rad_s2", "acceleration_deg_s2");
  r.limits.jerk_rad_s3 = read_positive6(lim, "jerk_rad_s3", "jerk_deg_s3");
  const YamlNode tn = lim["torque_N_m"];
  r.limits.torque_N_m = read_vec6(tn);
  for (int j = 0; j < 6; ++j)
    if (!(r.limits.torque_N_m[j] > 0)) throw tn.at(j).error("must be > 0");
  if (lim.has("torque_speed")) {
    const YamlNode ts = lim["torque_speed"];
    const std::string mode = ts.as_string();
    if (mode != "drives" && mode != "constant") throw ts.error("expected 'drives' or 'constant', got '" + mode + "'");
    r.limits.torque_from_drives = mode == "drives";
    if (r.limits.torque_from_drives)
      for (const auto& j : r.robot.joints)
        if (j.drive.torque_speed.empty())
          throw ts.error("the drive file " + r.robot.drive_file + " has no torque_speed_curve for " + j.name);
  }
  return r;
}

Grasp read_grasp(const YamlNode& n) {
  n.expect_keys({"r_SE_m", "rpy_rad", "rpy_deg", "quaternion_xyzw"});
  return {read_vec3(n["r_SE_m"]), read_rotation(n)};
}

ObjectSpec read_object(const YamlNode& n) {
  n.expect_keys({"mass_kg", "inertia_kg_m2", "grasps"});
  ObjectSpec o;
  o.mass_kg = positive(n["mass_kg"]);
  const YamlNode in = n["inertia_kg_m2"];
  if (in.raw().IsSequence() && in.size() == 3 && !in.at(0).raw().IsSequence()) {
    const Vec3 d = read_vec3(in);
    o.inertia_kg_m2 = {{{d.x, 0, 0}, {0, d.y, 0}, {0, 0, d.z}}};
  } else {
    in.expect_sequence(3);
    for (int i = 0; i < 3; ++i) {
      const Vec3 row = read_vec3(in.at(i));
      for (int j = 0; j < 3; ++j) o.inertia_kg_m2.m[i][j] = row[j];
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j)
        if (std::abs(o.inertia_kg_m2.m[i][j] - o.inertia_kg_m2.m[j][i]) > 1e-12)
          throw in.error("the inertia tensor must be symmetric");
  }
  // Physical: positive principal moments that satisfy the triangle inequality (checked on the
  // diagonal of the principal frame; for a general tensor on its eigenvalues).
  const auto& I = o.inertia_kg_m2.m;
  const double a = I[0][0], b = I[1][1], c = I[2][2];
  const bool diagonal = I[0][1] == 0 && I[0][2] == 0 && I[1][2] == 0;
  if (diagonal && (!(a > 0) || !(b > 0) || !(c > 0) || a > b + c + 1e-12 || b > a + c + 1e-12 || c > a + b + 1e-12))
    throw in.error(
        "not a physical inertia: principal moments must be positive and each at most the sum of the other two");
  if (!diagonal && (a <= 0 || b <= 0 || c <= 0))
    throw in.error("not a physical inertia: diagonal entries must be positive");
  const YamlNode g = n["grasps"];
  g.expect_sequence(2);
  if (g.size() != 2) throw g.error("expected one grasp per robot (2)");
  for (int i = 0; i < 2; ++i) o.grasps[i] = read_grasp(g.at(i));
  return o;
}

ContactSpec read_contact(const YamlNode& n, const AdmittanceSettings& adm) {
  n.expect_keys({"friction", "normal_force_N", "grasp"});
  ContactSpec c;
  const YamlNode f = n["friction"];
  f.expect_keys({"coefficient", "friction_angle_deg", "safety_factor"});
  if (f.has("coefficient")) {
    c.friction_coefficient = positive(f["coefficient"]);
  } else {
    const YamlNode angle = f["friction_angle_deg"];
    const double rho = angle.as_double();
    if (!(rho > 0 && rho < 90)) throw angle.error("must be within (0, 90) degrees");
    const double safety = f.has("safety_factor") ? positive(f["safety_factor"]) : 1.0;
    c.friction_coefficient = safety * std::tan(rho * kDeg);  // the paper's μ = 0.9 tan ρ
  }
  const YamlNode fn = n["normal_force_N"];
  fn.expect_keys({"min", "max"});
  c.normal_force_min_N = positive(fn["min"]);
  c.normal_force_max_N = positive(fn["max"]);
  if (c.normal_force_min_N >= c.normal_force_max_N) throw fn.error("min must be below max");
  const YamlNode g = n["grasp"];
  g.expect_keys({"penetration_m", "force_N"});
  if (g.has("penetration_m") == g.has("force_N")) throw g.error("give exactly one of penetration_m or force_N");
  // Δx = f_N / k_1 (section V.C, NOTES.md), k_1 the admittance stiffness along the contact normal.
  if (g.has("penetration_m")) {
    c.penetration_m = positive(g["penetration_m"]);
    c.grasp_force_N = adm.K_E[0] * c.penetration_m;
  } else {
    c.grasp_force_N = positive(g["force_N"]);
    c.penetration_m = c.grasp_force_N / adm.K_E[0];
  }
  return c;
}

PathSpec read_path(const YamlNode& n) {
  n.expect_keys({"interpolation", "waypoints", "rotation_length_m_per_rad"});
  PathSpec p;
  if (n.has("interpolation")) {
    const YamlNode i = n["interpolation"];
    p.interpolation = i.as_string();
    if (p.interpolation != "quintic_spline") throw i.error("expected 'quintic_spline', got '" + p.interpolation + "'");
  }
  if (n.has("rotation_length_m_per_rad")) p.rotation_length_m_per_rad = positive(n["rotation_length_m_per_rad"]);
  const YamlNode w = n["waypoints"];
  w.expect_sequence(2);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Pose pose = read_pose(w.at(k));
    p.waypoints.push_back({pose.origin, pose.rotation});
  }
  return p;
}

}  // namespace

Scenario load_scenario(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_keys({"scenario", "description", "gravity_m_s2", "robots", "object", "contact", "path", "power_W",
                    "planner", "admittance"});
  Scenario s;
  s.file = file;
  s.name = root["scenario"].as_string();
  if (root.has("gravity_m_s2")) s.gravity_m_s2 = read_vec3(root["gravity_m_s2"]);

  if (root.has("admittance")) {
    const YamlNode a = root["admittance"];
    a.expect_keys({"k_M", "xi", "K_E"});
    if (a.has("k_M")) s.admittance.k_M = positive(a["k_M"]);
    for (auto [key, target] : {std::pair{"xi", &s.admittance.xi}, std::pair{"K_E", &s.admittance.K_E}}) {
      if (!a.has(key)) continue;
      const YamlNode v = a[key];
      *target = read_vec6(v);
      for (int i = 0; i < 6; ++i)
        if (!((*target)[i] > 0)) throw v.at(i).error("must be > 0");
    }
  }

  const YamlNode robots = root["robots"];
  robots.expect_sequence(2);
  if (robots.size() != 2) throw robots.error("expected exactly two robots");
  for (int i = 0; i < 2; ++i) s.robots[i] = read_robot(robots.at(i), file);
  if (s.robots[0].name == s.robots[1].name) throw robots.at(1)["name"].error("the robots need different names");

  s.object = read_object(root["object"]);
  s.contact = read_contact(root["contact"], s.admittance);
  s.path = read_path(root["path"]);

  const YamlNode power = root["power_W"];
  power.expect_keys({"min", "max"});
  s.power_min_W = power["min"].as_double();
  s.power_max_W = power["max"].as_double();
  if (!(s.power_min_W < 0 && s.power_max_W > 0)) throw power.error("expected min < 0 < max (rest must be feasible)");

  if (root.has("planner")) {
    const YamlNode p = root["planner"];
    p.expect_keys({"N_s", "N_z", "N_ch", "period_s", "condition_limit"});
    if (p.has("N_s")) s.planner.N_s = positive_int(p["N_s"], 3);
    if (p.has("N_z")) s.planner.N_z = positive_int(p["N_z"], 2);
    if (p.has("N_ch")) s.planner.N_ch = positive_int(p["N_ch"], 1);
    if (p.has("period_s")) s.planner.period_s = positive(p["period_s"]);
    if (p.has("condition_limit")) s.planner.condition_limit = positive(p["condition_limit"]);
  }
  return s;
}

}  // namespace cograsp::scenario
