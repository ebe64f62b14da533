// The scenario file (docs/scenario.md): strict YAML, every error naming file, line and key.
#include <cmath>
#include <filesystem>

#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/math/so3.hpp"
#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/robot/rigid_body.hpp"
#include "planner_host/scenario/fields.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::scenario {
namespace {

using io::YamlNode;
using namespace fields;
constexpr double kDeg = M_PI / 180.0;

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
  // Physical: positive principal moments that satisfy the triangle inequality.
  if (const std::string why = robot::why_not_physical(o.inertia_kg_m2); !why.empty()) throw in.error(why);
  if (!(robot::principal_moments(o.inertia_kg_m2)[0] > 0))
    throw in.error("not a physical inertia: principal moments must be positive (a rigid body, not a rod)");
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
  if (f.has("coefficient") == f.has("friction_angle_deg"))
    throw f.error("give exactly one of coefficient or friction_angle_deg (with its safety_factor)");
  if (f.has("coefficient") && f.has("safety_factor"))
    throw f["safety_factor"].error("belongs to friction_angle_deg; a coefficient is used as given");
  if (f.has("coefficient")) {
    c.friction_coefficient = c.physical_friction_coefficient = positive(f["coefficient"]);
  } else {
    const YamlNode angle = f["friction_angle_deg"];
    const double rho = angle.as_double();
    if (!(rho > 0 && rho < 90)) throw angle.error("must be within (0, 90) degrees");
    const double safety = f.has("safety_factor") ? positive(f["safety_factor"]) : 1.0;
    c.physical_friction_coefficient = std::tan(rho * kDeg);
    c.friction_coefficient = safety * c.physical_friction_coefficient;  // the paper's μ = 0.9 tan ρ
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

constexpr double kLargestCoordinate_m = 1000;  // a workcell, not a planet
constexpr double kSmallestStep_m = 1e-6;       // between waypoints, position plus rotation length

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
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(pose.origin[i]) <= kLargestCoordinate_m))
        throw w.at(k).error("a position beyond " + std::to_string(static_cast<int>(kLargestCoordinate_m)) +
                            " m from the world origin");
    if (k > 0) {
      // The path's parameter runs along the poses: two that coincide leave it no length to run.
      const auto& prev = p.waypoints.back();
      const Vec3 d = pose.origin - prev.position_m;
      const double apart = std::sqrt(num::dot(d, d)) +
                           p.rotation_length_m_per_rad * math::rotation_angle_between(prev.rotation, pose.rotation);
      if (!(apart >= kSmallestStep_m))
        throw w.at(k).error("the same pose as waypoint " + std::to_string(k - 1) + " (within 1 µm and 1 µrad)");
    }
    p.waypoints.push_back({pose.origin, pose.rotation});
  }
  return p;
}

// `paper`, `regulated`, or a map with the law and the regulation's settings.
GraspControlSettings read_grasp_control(const YamlNode& n) {
  GraspControlSettings g;
  auto law = [](const YamlNode& v) {
    const std::string name = v.as_string();
    if (name == "paper") return GraspControlLaw::paper;
    if (name == "regulated") return GraspControlLaw::regulated;
    throw v.error("unknown grasp-control law '" + name + "' (expected paper or regulated)");
  };
  if (!n.raw().IsMap()) {
    g.law = law(n);
    return g;
  }
  n.expect_keys({"law", "bandwidth_hz", "correction_limit_m", "rate_limit_m_s", "settle_tolerance_N"});
  if (n.has("law")) g.law = law(n["law"]);
  if (n.has("bandwidth_hz")) g.bandwidth_hz = positive(n["bandwidth_hz"]);
  if (n.has("correction_limit_m")) g.correction_limit_m = positive(n["correction_limit_m"]);
  if (n.has("rate_limit_m_s")) g.rate_limit_m_s = positive(n["rate_limit_m_s"]);
  if (n.has("settle_tolerance_N")) g.settle_tolerance_N = positive(n["settle_tolerance_N"]);
  return g;
}

}  // namespace

Scenario load_scenario(const std::string& file) {
  return load_scenario(YamlNode::load_file(file));
}

Scenario load_scenario(const YamlNode& root) {
  const std::string& file = root.file();
  root.expect_keys({"scenario", "mode", "description", "gravity_m_s2", "robots", "object", "contact", "path", "power_W",
                    "planner", "admittance", "grasp_control", "sil", "sweep"});
  Scenario s;
  s.file = file;
  s.name = root["scenario"].as_string();
  if (root.has("mode") && root["mode"].as_string() != "cooperative_grasp")
    throw root["mode"].error(
        "this is a cooperative_grasp scenario loader (joint_space scenarios: load_joint_scenario)");
  if (root.has("gravity_m_s2")) s.gravity_m_s2 = read_vec3(root["gravity_m_s2"]);

  if (root.has("admittance") && !root["admittance"].raw().IsMap()) {
    // `auto`: the planner chooses the normal axis for the plan (task/admittance_choice.hpp).
    const YamlNode a = root["admittance"];
    if (a.as_string() != "auto") throw a.error("expected auto or a map of k_M, xi and K_E, got " + a.as_string());
    s.admittance.automatic = true;
  } else if (root.has("admittance")) {
    const YamlNode a = root["admittance"];
    a.expect_keys({"k_M", "xi", "K_E"});
    // k_M as the paper has it, one factor for every axis, or one per contact-frame axis.
    if (a.has("k_M") && !a["k_M"].raw().IsSequence()) s.admittance.k_M.fill(positive(a["k_M"]));
    for (auto [key, target] : {std::pair{"k_M", &s.admittance.k_M}, std::pair{"xi", &s.admittance.xi},
                               std::pair{"K_E", &s.admittance.K_E}}) {
      if (!a.has(key) || (key == std::string("k_M") && !a[key].raw().IsSequence())) continue;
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

  read_planner(root, s.planner);
  if (root.has("grasp_control")) s.grasp_control = read_grasp_control(root["grasp_control"]);

  if (root.has("sil")) {
    const YamlNode n = root["sil"];
    n.expect_keys({"plant", "slip_threshold_m", "contact_stiffness_N_m", "contact_damping_N_s_m", "geometric_error_m",
                   "ft_noise_N", "bristle_stiffness_per_m", "bristle_damping_s_per_m"});
    if (n.has("plant")) {
      const YamlNode p = n["plant"];
      const std::string name = p.as_string();
      if (name != "ideal" && name != "realistic")
        throw p.error("unknown plant '" + name + "' (expected ideal or realistic)");
      s.sil.plant = name == "ideal" ? PlantModel::ideal : PlantModel::realistic;
    }
    if (n.has("slip_threshold_m")) s.sil.slip_threshold_m = positive(n["slip_threshold_m"]);
    if (n.has("contact_stiffness_N_m")) s.sil.contact_stiffness_N_m = positive(n["contact_stiffness_N_m"]);
    if (n.has("contact_damping_N_s_m")) s.sil.contact_damping_N_s_m = positive(n["contact_damping_N_s_m"]);
    if (n.has("bristle_stiffness_per_m")) s.sil.bristle_stiffness_per_m = positive(n["bristle_stiffness_per_m"]);
    if (n.has("bristle_damping_s_per_m")) s.sil.bristle_damping_s_per_m = positive(n["bristle_damping_s_per_m"]);
    for (auto [key, target] :
         {std::pair{"geometric_error_m", &s.sil.geometric_error_m}, std::pair{"ft_noise_N", &s.sil.ft_noise_N}}) {
      if (!n.has(key)) continue;
      *target = n[key].as_double();
      if (!(*target >= 0)) throw n[key].error("must be >= 0");
    }
  }
  return s;
}

}  // namespace cograsp::scenario
