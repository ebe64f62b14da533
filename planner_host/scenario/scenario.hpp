// A cooperative-grasping scenario as the planner takes it: two robots, the object and its grasp,
// the contact, the object's path, the limits and the planner's and controller's settings.
// Loaded and validated from YAML by load_scenario (schema: docs/scenario.md). SI units throughout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "firmware/model/chain.hpp"
#include "planner_host/io/yaml_reader.hpp"
#include "planner_host/robot/robot_description.hpp"

namespace cograsp::scenario {

using Q = model::DoubleQuantities;
using Pose = model::Pose<Q>;
using Vec3 = num::Vec3<double>;
using Mat3 = num::Mat3<double>;
using Vec6 = std::array<double, 6>;
// One value per joint of a robot's chain: 6 for the cooperative grasp, 1 to kMaxArmJoints for a
// joint-space path.
using JointValues = std::vector<double>;
inline constexpr int kMaxArmJoints = 7;

struct JointLimits {
  JointValues velocity_rad_s;
  JointValues acceleration_rad_s2;
  JointValues jerk_rad_s3;
  bool has_torque = true;           // joint-space scenarios may leave the torque unconstrained
  JointValues torque_N_m;           // at rest
  bool torque_from_drives = false;  // the drive file's torque-speed curves, scaled to torque_N_m at rest
  // Where each limit came from (velocity, acceleration, jerk, torque; per joint): "scenario",
  // "<joint_limits.yaml>:<line>", "URDF <file>", or "none" (an unlimited torque).
  std::array<std::vector<std::string>, 4> source;
};

struct RobotSetup {
  std::string name;
  robot::RobotDescription robot;  // with its drive file
  Pose base_in_world;
  Pose tool_in_flange;        // contact frame in the tip link frame: x along the surface normal, away from the object
  JointValues initial_q_rad;  // selects the inverse-kinematics branch (empty: not given)
  JointLimits limits;
  int joints() const { return static_cast<int>(robot.joints.size()); }
  robot::RobotDescription with_contact_tool() const;  // the chain's tool frame at the contact frame
};

struct Grasp {
  Vec3 r_SE_m;  // from the COM to the contact point, object frame
  Mat3 R_SE;    // contact frame in the object frame
};

// The object frame has its origin at the centre of mass S (the path is that of S, eq. 15).
struct ObjectSpec {
  double mass_kg = 0;
  Mat3 inertia_kg_m2{};  // Θ_S about the COM, object-frame axes
  std::array<Grasp, 2> grasps;
};

struct ContactSpec {
  double friction_coefficient = 0;  // μ the planner keeps the contact forces within (31)–(37)
  // The contact's own μ, which the SIL plant has: tan ρ when the scenario gives the friction angle
  // and a safety factor (the factor is the planner's margin against it), else μ itself.
  double physical_friction_coefficient = 0;
  double normal_force_min_N = 0;
  double normal_force_max_N = 0;
  double penetration_m = 0;  // virtual penetration Δx
  double grasp_force_N = 0;  // k_1 Δx: the internal force the penetration stands for
};

struct Waypoint {
  Vec3 position_m;  // of the object frame's origin, world
  Mat3 rotation;    // object frame in the world
};

struct PathSpec {
  std::string interpolation = "quintic_spline";
  std::vector<Waypoint> waypoints;
  double rotation_length_m_per_rad = 0.1;  // weight of rotation in the chord-length parameterisation
};

// What a grid may be: DP3 keeps N_s x N_z x 3 arrivals of 72 bytes and the problem (N_s - 1) N_ch
// samples of about 1 KB, so the largest grids need a few GB; the period is the controller's cycle.
struct GridLimits {
  int N_s_min = 4, N_s_max = 20000;
  int N_z_min = 2, N_z_max = 100000;
  int N_ch_min = 1, N_ch_max = 100;
  double period_min_s = 1e-5, period_max_s = 1;
};
inline constexpr GridLimits kGrid{};

struct PlannerSettings {
  int N_s = 102;
  int N_z = 1020;
  int N_ch = 10;
  double period_s = 400e-6;
  double condition_limit = 100;  // of J (m, rad): beyond it a path point counts as singular
};

struct AdmittanceSettings {
  Vec6 k_M{1, 1, 1, 1, 1, 1};  // M_E = diag(k_M) diag(Λ_E), per contact-frame axis (38)
  Vec6 xi{4, 4, 4, 4, 4, 4};
  Vec6 K_E{1e4, 8e3, 8e3, 500, 500, 500};  // N/m, N/m, N/m, N m/rad ×3
  // `admittance: auto`: the planner chooses k_M,1 for the plan (task/admittance_choice.hpp),
  // plan.json records them, and the table and the SIL take them from there.
  bool automatic = false;
};

// How the controller holds the grasp force (docs/controller.md): the paper's constant virtual
// penetration, or regulated towards the planned f_N by a bounded correction of it.
enum class GraspControlLaw { paper, regulated };
struct GraspControlSettings {
  GraspControlLaw law = GraspControlLaw::regulated;
  double bandwidth_hz = 20;          // ω_I / 2π (docs/controller.md: measured 5…80 Hz)
  double correction_limit_m = 0.02;  // |δ| at it: fault (twice the paper's 10 mm errors)
  double rate_limit_m_s = 0.25;      // |δ'| at most
  double settle_tolerance_N = 5;     // the press ends with |f_N* − f_N| below it
};

// The SIL bench's plant and its verdict (docs/sil.md). The ideal plant applies each command at once
// to rigid joints; the realistic one adds what real drives put between command and contact: a cycle
// of latency, the drives' torque loop and the gears' elasticity (from the drive files).
enum class PlantModel { ideal, realistic };
struct SilSettings {
  PlantModel plant = PlantModel::realistic;
  double slip_threshold_m = 0.5e-3;    // the grasp held only if slip stays below it
  double contact_stiffness_N_m = 2e5;  // pad and sensor compliance
  double contact_damping_N_s_m = 400;
  double bristle_stiffness_per_m = 2e4;  // LuGre σ0 and σ1 of the pads' friction, per newton of f_N
  double bristle_damping_s_per_m = 20;
  double geometric_error_m = 0;  // the simulated robots off their model
  double ft_noise_N = 0.2;       // F/T force noise, standard deviation
};

struct Scenario {
  std::string file;
  std::string name;
  Vec3 gravity_m_s2{0, 0, -9.81};
  std::array<RobotSetup, 2> robots;
  ObjectSpec object;
  ContactSpec contact;
  PathSpec path;
  double power_min_W = 0;
  double power_max_W = 0;
  PlannerSettings planner;
  AdmittanceSettings admittance;
  GraspControlSettings grasp_control;
  SilSettings sil;
};

// Reads and validates a scenario; file names inside are relative to the scenario's folder.
// Throws io::InputError naming the file, line and key.
Scenario load_scenario(const std::string& file);
// The same from a document already read (a file, or a map built in memory, as the Python module
// does): errors name root.file(), and file names inside are relative to its folder.
Scenario load_scenario(const io::YamlNode& root);

}  // namespace cograsp::scenario
