#include "sim/bench/sil_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>

#include "firmware/app/control_cycle.hpp"
#include "firmware/app/replay.hpp"
#include "firmware/control/fixed_controller.hpp"
#include "firmware/model/jacobian.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/lu_solve.hpp"
#include "hal/sim/sim_devices.hpp"
#include "planner_host/control/controller_setup.hpp"
#include "planner_host/math/so3.hpp"
#include "planner_host/planner/plan.hpp"
#include "sim/plant/integrator.hpp"
#include "tables/compiler/table_compiler.hpp"

namespace cograsp::sim {
namespace {

using H = hal::FixedFormats;

}  // namespace

PlantSetup plant_setup(const planner::PlanScenario& s) {
  PlantSetup p;
  for (int r = 0; r < 2; ++r) {
    const task::RobotKinematics& k = s.robot(r);
    p.robots[r].chain = k.chain();
    p.robots[r].base_in_world = k.setup().base_in_world;
    for (int j = 0; j < 6; ++j) {
      p.robots[r].gear_ratio[j] = k.chain().drives[j].gear_ratio;
      p.robots[r].joint_torque_limit[j] = k.setup().limits.torque_N_m[j];
    }
  }
  const scenario::Scenario& g = *s.grasp();
  p.object.mass_kg = g.object.mass_kg;
  p.object.inertia_kg_m2 = g.object.inertia_kg_m2;
  for (int i = 0; i < 2; ++i) p.object.faces[i] = {g.object.grasps[i].R_SE, g.object.grasps[i].r_SE_m};
  p.contact.friction.mu = g.contact.physical_friction_coefficient;  // the plan's μ keeps a margin to it
  p.contact.stiffness_N_m = g.sil.contact_stiffness_N_m;
  p.contact.damping_N_s_m = g.sil.contact_damping_N_s_m;
  p.gravity = s.gravity_m_s2();
  return p;
}

namespace {

// The plant's robots off the model: base offsets of `e` and joint origins off by up to e/10, drawn
// from a fixed seed so that runs repeat.
void perturb(PlantSetup& p, double e) {
  if (e <= 0) return;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto direction = [&] {
    Vec3 d{u(rng), u(rng), u(rng)};
    const double n = std::sqrt(num::dot(d, d));
    return num::scale(1.0 / n, d);
  };
  for (PlantRobot& r : p.robots) {
    r.base_in_world.origin += num::scale(e, direction());
    for (auto& j : r.chain.joints) j.origin += num::scale(0.1 * e * std::abs(u(rng)), direction());
  }
}

// Newton's method on the plant's own (true) kinematics: the configuration that puts robot r's pad at
// `target` (world).
bool touch(const PlantRobot& r, const Pose& target, std::array<double, 6>& q) {
  for (int it = 0; it < 100; ++it) {
    model::JointVector<double, 6> qv{};
    for (int j = 0; j < 6; ++j) qv[j] = q[j];
    model::ChainKinematics<Q, 6> k{};
    model::forward_kinematics(r.chain, qv, k);
    const Mat3 R = num::mul<double>(r.base_in_world.rotation, k.tool.rotation);
    const Vec3 p = r.base_in_world.origin + r.base_in_world.rotation * k.tool.origin;
    const Vec3 dp = target.origin - p;
    const Vec3 dr = math::log_so3(num::mul<double>(target.rotation, num::transpose(R)));
    if (std::max(std::sqrt(num::dot(dp, dp)), std::sqrt(num::dot(dr, dr))) < 1e-11) return true;
    model::Jacobian<Q, 6> J{};
    model::jacobian(r.chain, k, J);
    num::Matrix<double, 6, 6> A{};
    num::Matrix<double, 6, 1> b{};
    for (int j = 0; j < 6; ++j) {
      const Vec3 lin = r.base_in_world.rotation * J.linear[j], ang = r.base_in_world.rotation * J.angular[j];
      for (int i = 0; i < 3; ++i) A(i, j) = lin[i], A(i + 3, j) = ang[i];
    }
    for (int i = 0; i < 3; ++i) b(i, 0) = dp[i], b(i + 3, 0) = dr[i];
    num::lu_solve(A, b);
    for (int j = 0; j < 6; ++j) q[j] += b(j, 0);
  }
  return false;
}

// The pad point in the object frame: its drift from where the grasp began is the slip.
Vec3 pad_in_object(const Plant& plant, int i, const double* y) {
  const Pose o = plant.object_pose(y);
  return num::transpose_times(o.rotation, plant.pad_pose(i, y).origin - o.origin);
}

double norm(const Vec3& v) {
  return std::sqrt(num::dot(v, v));
}

std::vector<std::uint8_t> replay_recording(const control::FixedControllerConfig& config,
                                           const std::vector<control::FixedCycleInputs>& inputs,
                                           const std::vector<control::FixedCycleOutputs>& outputs) {
  const auto cycles = static_cast<std::uint32_t>(inputs.size());
  std::vector<std::uint8_t> bytes(app::replay_size(cycles), 0);
  app::write_replay_header(cycles, bytes.data());
  std::memcpy(bytes.data() + app::replay_config_offset(), &config, sizeof(config));
  for (std::uint32_t n = 0; n < cycles; ++n) {
    std::memcpy(bytes.data() + app::replay_inputs_offset(n), &inputs[n], sizeof(inputs[n]));
    std::memcpy(bytes.data() + app::replay_outputs_offset(cycles, n), &outputs[n], sizeof(outputs[n]));
  }
  return bytes;
}

}  // namespace

SilResult run_sil(const planner::PlanDirectory& plan, const SilOptions& opt) {
  auto say = [&](const std::string& m) {
    if (opt.progress) opt.progress(m);
  };
  const planner::PlanScenario scenario(plan.scenario_file());
  if (!scenario.grasp()) throw std::invalid_argument("sil needs a cooperative-grasping scenario");
  const scenario::Scenario& grasp = *scenario.grasp();
  const auto dconfig = control_setup::double_config(scenario);
  const auto fconfig = control_setup::fixed_config(dconfig);
  const std::vector<std::uint8_t> table = tables::read_table_file(plan.dir + "/table.bin");
  tables::TableView view;
  const tables::TableError table_status = control::open_table(fconfig, table.data(), table.size(), view);
  if (table_status != tables::TableError::ok)
    throw std::runtime_error(plan.dir +
                             "/table.bin: the controller refuses the table: " + tables::describe(table_status));
  const tables::TableInterpolator interp(view);
  control::FixedController controller(fconfig, interp);
  controller.boot(table_status);

  // The plant, and the start: the object at the path's start, the pads touching its faces.
  PlantSetup setup = plant_setup(scenario);
  const double geometric_error = opt.geometric_error_m >= 0 ? opt.geometric_error_m : grasp.sil.geometric_error_m;
  const double ft_noise = grasp.sil.ft_noise_N, slip_threshold = grasp.sil.slip_threshold_m;
  perturb(setup, geometric_error);
  Plant plant(setup);
  std::vector<double> y0(Plant::kStates, 0.0);
  const auto start = scenario.task_model()->object_path().kinematics(0);
  tables::RobotReference first[2];
  interp.at(0, first);
  for (int r = 0; r < 2; ++r) {
    const scenario::Pose face{num::mul<double>(start.R, grasp.object.grasps[r].R_SE),
                              start.r + start.R * grasp.object.grasps[r].r_SE_m};
    std::array<double, 6> q{};
    for (int j = 0; j < 6; ++j) q[j] = num::to_double(first[r].q[j]);
    if (!touch(setup.robots[r], face, q))
      throw std::runtime_error("sil: no touching start configuration for robot " + std::to_string(r + 1));
    for (int j = 0; j < 6; ++j) y0[r * Plant::kRobotStates + j] = q[j];
  }
  for (int k = 0; k < 3; ++k) y0[Plant::kObject + k] = start.r[k];
  {
    // Rotation matrix to quaternion (the start orientation is far from a half turn).
    const Mat3& R = start.R;
    const double w = 0.5 * std::sqrt(std::max(0.0, 1 + R.m[0][0] + R.m[1][1] + R.m[2][2]));
    y0[Plant::kObject + 3] = w;
    y0[Plant::kObject + 4] = (R.m[2][1] - R.m[1][2]) / (4 * w);
    y0[Plant::kObject + 5] = (R.m[0][2] - R.m[2][0]) / (4 * w);
    y0[Plant::kObject + 6] = (R.m[1][0] - R.m[0][1]) / (4 * w);
  }
  plant.set_object_supported(true);
  Integrator integ(plant, y0);

  // The simulated devices behind the hal interfaces.
  hal::sim::SimDrive drives[2][6];
  hal::sim::SimFtSensor ft[2];
  hal::sim::SimClock clock;
  app::Hardware<control::FixedControl> hw{&clock, {}, {&ft[0], &ft[1]}};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) hw.drives[r][j] = &drives[r][j];
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double count_rad = 2 * M_PI / opt.encoder_counts_per_rev;
  const double dt = fconfig.period_us * 1e-6;
  const double alpha = 1 - std::exp(-2 * M_PI * opt.ft_filter_hz * dt);  // low-pass per tick
  Vec3 filtered_f[2]{}, filtered_m[2]{};
  auto quantize = [](double x, double step) { return step * std::nearbyint(x / step); };

  const std::vector<double> plan_s = plan.trajectory.column("s");
  SilResult res;
  std::vector<RootEvent> events;
  Vec3 slip_origin[2]{};
  bool released = false;
  double hold_left = opt.hold_s, t_release = 0;
  std::vector<control::FixedCycleInputs> recorded_inputs;
  std::vector<control::FixedCycleOutputs> recorded_outputs;
  const auto wall0 = std::chrono::steady_clock::now();
  int last_mode = -1;
  for (std::uint32_t n = 0; integ.time() < opt.time_limit_s; ++n) {
    const double* y = integ.state();
    // Sensors: encoders on the motor side, the F/T sensor at the pad (bias, noise, resolution).
    for (int r = 0; r < 2; ++r) {
      const PlantRobot& pr = plant.setup().robots[r];
      for (int j = 0; j < 6; ++j) {
        const double G = pr.gear_ratio[j];
        const double angle = quantize(G * y[r * Plant::kRobotStates + j], count_rad);
        const double speed = G * y[r * Plant::kRobotStates + 6 + j];
        drives[r][j].reading = {num::to_fixed_as<H::MotorAngle>(angle), num::to_fixed_as<H::MotorVelocity>(speed),
                                hal::DriveStatus::disabled, true, 0};
      }
      Vec3 f, m;
      plant.pad_wrench(r, y, f, m);
      filtered_f[r] += num::scale(alpha, f - filtered_f[r]);
      filtered_m[r] += num::scale(alpha, m - filtered_m[r]);
      f = filtered_f[r], m = filtered_m[r];
      auto& s = ft[r].reading;
      for (int k = 0; k < 3; ++k) {
        s.force[k] = num::to_fixed_as<H::Force>(
            quantize(f[k] + opt.ft_bias_N * (k == 0 ? 1 : -0.5) + ft_noise * noise(rng), opt.ft_resolution_N));
        s.moment[k] =
            num::to_fixed_as<H::Torque>(quantize(m[k] + 0.01 * ft_noise * noise(rng), 0.01 * opt.ft_resolution_N));
      }
      s.counter = n;
    }
    app::run_cycle(hw, controller, [&](const control::FixedCycleInputs& in, const control::FixedCycleOutputs& out) {
      if (opt.record_replay) recorded_inputs.push_back(in), recorded_outputs.push_back(out);
    });
    std::array<std::array<double, 6>, 2> tau{};
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j)
        tau[r][j] = num::to_double(drives[r][j].last.torque) * plant.setup().robots[r].gear_ratio[j];
    plant.set_joint_torques(tau);

    const control::Mode mode = controller.mode();
    if (static_cast<int>(mode) != last_mode) {
      say("t = " + std::to_string(integ.time()).substr(0, 6) + " s: " + control::describe(mode));
      last_mode = static_cast<int>(mode);
    }
    if (!released && (mode == control::Mode::follow || mode == control::Mode::hold_end)) {
      released = true, t_release = integ.time();
      plant.set_object_supported(false);
      for (int i = 0; i < 2; ++i) slip_origin[i] = pad_in_object(plant, i, y);
    }

    // Record, then integrate to the next tick.
    SilSample x{};
    x.t = integ.time();
    x.mode = static_cast<int>(mode);
    x.sample = controller.sample();
    const Pose obj = plant.object_pose(y);
    for (int k = 0; k < 3; ++k) x.object[k] = obj.origin[k];
    const auto planned =
        scenario.task_model()->object_path().kinematics(plan_s[std::min<std::size_t>(x.sample, plan_s.size() - 1)]);
    x.object_error = released ? norm(obj.origin - planned.r) : 0.0;
    for (int i = 0; i < 2; ++i) {
      const ContactState c = plant.contact(i, y);
      x.fN[i] = c.normal_force_N;
      x.fT[i] = c.tangential_force_N;
      x.penetration[i] = c.penetration_m;
      x.fN_measured[i] = num::to_double(controller.robot(i).normal_force);
      const Vec3 d = pad_in_object(plant, i, y) - slip_origin[i];
      const Vec3 normal = plant.setup().object.faces[i].rotation.col(0);
      x.slip[i] = released ? norm(d - num::scale(num::dot(d, normal), normal)) : 0.0;
      for (int j = 0; j < 6; ++j) x.q[i][j] = y[i * Plant::kRobotStates + j], x.tau[i][j] = tau[i][j];
    }
    res.samples.push_back(x);
    if (mode == control::Mode::hold_end) hold_left -= dt;
    if (hold_left <= 0 || mode == control::Mode::fault_hold || mode == control::Mode::quick_stop ||
        mode == control::Mode::refused)
      break;
    integ.advance_to((n + 1) * dt, events);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (opt.record_replay) res.replay = replay_recording(fconfig, recorded_inputs, recorded_outputs);

  // The summary: forces while carrying (released), slip, drop, path error, speed.
  nlohmann::json contacts = nlohmann::json::array();
  const double lo = grasp.contact.normal_force_min_N, hi = grasp.contact.normal_force_max_N;
  double slip_max = 0, pose_error_max = 0, out_s = 0;
  for (int i = 0; i < 2; ++i) {
    double fmin = INFINITY, fmax = -INFINITY, outside = 0;
    for (const SilSample& x : res.samples) {
      if (x.t < t_release || !released) continue;
      fmin = std::min(fmin, x.fN[i]), fmax = std::max(fmax, x.fN[i]);
      outside += (x.fN[i] < lo || x.fN[i] > hi) ? dt : 0.0;
      slip_max = std::max(slip_max, x.slip[i]);
    }
    out_s = std::max(out_s, outside);
    contacts.push_back({{"robot", i + 1}, {"fN_min", fmin}, {"fN_max", fmax}, {"fN_out_of_bounds_s", outside}});
  }
  for (const SilSample& x : res.samples) pose_error_max = std::max(pose_error_max, x.object_error);
  const bool lost_contact = released && std::any_of(res.samples.begin(), res.samples.end(), [&](const SilSample& x) {
                              return x.t > t_release && (x.fN[0] <= 0 || x.fN[1] <= 0);
                            });
  const bool dropped = lost_contact || pose_error_max > 0.05;
  const control::FaultRecord& f = controller.fault();
  res.summary = {{"scenario", grasp.name},
                 {"geometric_error_m", geometric_error},
                 {"plan", plan.dir},
                 {"contacts", contacts},
                 {"fN_band_N", {lo, hi}},
                 {"fN_out_of_bounds_s", out_s},
                 {"slip_max_m", slip_max},
                 {"slip_threshold_m", slip_threshold},
                 {"dropped", dropped},
                 {"object_pose_error_max_m", pose_error_max},
                 {"final_mode", control::describe(controller.mode())},
                 {"fault", control::describe(f.fault)},
                 {"simulated_s", integ.time()},
                 {"wall_s", wall},
                 {"realtime_factor", integ.time() / wall},
                 {"rhs_evaluations", integ.rhs_evaluations()},
                 {"cvode_steps", integ.steps()},
                 {"cvode_factorizations", integ.setups()},
                 {"contact_events", static_cast<int>(events.size())}};
  res.held = released && !dropped && slip_max < slip_threshold && f.fault == control::Fault::none &&
             controller.mode() == control::Mode::hold_end;
  res.summary["grasp_held"] = res.held;
  return res;
}

void write_sil(const std::string& dir, const SilResult& r) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv.precision(9);
  csv << "t,mode,sample";
  for (int i = 1; i <= 2; ++i)
    csv << ",r" << i << "_fN,r" << i << "_fN_measured,r" << i << "_fT,r" << i << "_penetration,r" << i << "_slip";
  csv << ",object_x,object_y,object_z,object_error";
  for (int i = 1; i <= 2; ++i)
    for (const char* w : {"q", "tau"})
      for (int j = 1; j <= 6; ++j) csv << ",r" << i << "_" << w << j;
  csv << "\n";
  for (const SilSample& x : r.samples) {
    csv << x.t << "," << x.mode << "," << x.sample;
    for (int i = 0; i < 2; ++i)
      csv << "," << x.fN[i] << "," << x.fN_measured[i] << "," << x.fT[i] << "," << x.penetration[i] << "," << x.slip[i];
    csv << "," << x.object[0] << "," << x.object[1] << "," << x.object[2] << "," << x.object_error;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 6; ++j) csv << "," << x.q[i][j];
      for (int j = 0; j < 6; ++j) csv << "," << x.tau[i][j];
    }
    csv << "\n";
  }
  planner::write_file_atomically(dir + "/sil.csv", csv.str());
  if (!r.replay.empty())
    planner::write_file_atomically(dir + "/replay.bin", std::string(r.replay.begin(), r.replay.end()));
  planner::write_file_atomically(dir + "/summary.json", r.summary.dump(2) + "\n");
}

bool write_sil_plots(const std::string& dir) {
  const std::string cmd =
      "/usr/bin/python3 '" + std::string(COGRASP_SOURCE_DIR) + "/scripts/plot_sil.py' '" + dir + "'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace cograsp::sim
