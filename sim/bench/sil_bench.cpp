#include "sim/bench/sil_bench.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "firmware/app/control_cycle.hpp"
#include "firmware/app/replay.hpp"
#include "firmware/control/fixed_controller.hpp"
#include "firmware/num/fixed_host.hpp"
#include "hal/sim/sim_devices.hpp"
#include "planner_host/control/controller_setup.hpp"
#include "planner_host/control/table_refusal.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/io/number_text.hpp"
#include "planner_host/planner/plan_grasp_force.hpp"
#include "planner_host/task/contact_loop.hpp"
#include "sim/bench/initial_state.hpp"
#include "sim/bench/sil_summary.hpp"
#include "sim/plant/integrator.hpp"

namespace cograsp::sim {

namespace {

// The realistic plant's drives of one robot, from its drive file.
void realistic_drives(const scenario::RobotSetup& robot, PlantRobot& p) {
  const std::array<task::DriveLoop, 6> drives = task::elastic_drives(
      robot, "the realistic SIL plant needs every joint's gear stiffness (or the scenario's sil.plant: ideal)");
  for (std::size_t j = 0; j < 6; ++j) {
    p.torque_bandwidth_hz[j] = drives[j].torque_bandwidth_hz;
    p.gear_stiffness_N_m_per_rad[j] = drives[j].gear_stiffness_N_m_per_rad;
    p.gear_damping_N_m_s_per_rad[j] = drives[j].gear_damping_N_m_s_per_rad;
  }
}

}  // namespace

PlantSetup plant_setup(const planner::PlanScenario& s, scenario::PlantModel model) {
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
  p.contact.friction.sigma0_per_m = g.sil.bristle_stiffness_per_m;
  p.contact.friction.sigma1_s_per_m = g.sil.bristle_damping_s_per_m;
  p.gravity = s.gravity_m_s2();
  if (model == scenario::PlantModel::realistic) {
    for (int r = 0; r < 2; ++r) realistic_drives(g.robots[r], p.robots[r]);
    p.elastic_joints = true;
  }
  return p;
}

namespace {

// The firmware controller on the plan's table, booted as the image boots it.
class ControllerUnderTest {
 public:
  ControllerUnderTest(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario,
                      const control_setup::ControllerSettings& settings)
      : config_(control_setup::fixed_config(control_setup::double_config(scenario, settings))),
        table_(io::read_bytes(plan.dir + "/table.bin")) {
    // A table older than the plan's trajectory was compiled from an earlier plan.
    std::error_code e;
    const auto table_time = std::filesystem::last_write_time(plan.dir + "/table.bin", e);
    const auto plan_time = std::filesystem::last_write_time(plan.dir + "/trajectory.csv", e);
    if (!e && table_time < plan_time)
      throw io::input_error(plan.dir + "/table.bin", 0, "",
                            "is older than the plan's trajectory.csv (run cograsp table compile " + plan.dir + ")");
    tables::TableFinding where;
    const tables::TableError status = control::open_table(config_, table_.data(), table_.size(), view_, &where);
    if (status != tables::TableError::ok)
      throw io::input_error(plan.dir + "/table.bin", 0, "",
                            "the controller refuses the table: " +
                                control_setup::describe_table_refusal(status, where, config_.period_us));
    interpolator_ = std::make_unique<tables::TableInterpolator>(view_);
    controller_ = std::make_unique<control::FixedController>(config_, *interpolator_);
    controller_->boot(status);
  }
  ControllerUnderTest(const ControllerUnderTest&) = delete;
  ControllerUnderTest& operator=(const ControllerUnderTest&) = delete;

  const control::FixedControllerConfig& config() const { return config_; }
  const tables::TableInterpolator& table() const { return *interpolator_; }
  control::FixedController& controller() { return *controller_; }

 private:
  control::FixedControllerConfig config_;
  std::vector<std::uint8_t> table_;
  tables::TableView view_;
  std::unique_ptr<tables::TableInterpolator> interpolator_;
  std::unique_ptr<control::FixedController> controller_;
};

// The simulated devices behind the hal interfaces, and the sensor models that feed them.
struct Devices {
  hal::sim::SimDrive drives[2][6];
  hal::sim::SimFtSensor ft[2];
  hal::sim::SimClock clock;
  app::Hardware<control::FixedControl> hardware{&clock, {}, {&ft[0], &ft[1]}};
  Devices() {
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) hardware.drives[r][j] = &drives[r][j];
  }
  Devices(const Devices&) = delete;
  Devices& operator=(const Devices&) = delete;
};

// The readings of every device, to restore one whose frame is lost.
struct Readings {
  hal::DriveFeedback<hal::FixedFormats> drives[2][6];
  hal::FtSample<hal::FixedFormats> ft[2];
  explicit Readings(const Devices& d) {
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < 6; ++j) drives[r][j] = d.drives[r][j].reading;
      ft[r] = d.ft[r].reading;
    }
  }
};

// One lost frame every `every` cycles (SilOptions::lost_frame_every): the device, one of the 12
// drives and 2 F/T sensors, drawn per loss; its reading stays the previous cycle's, a drive's marked
// not fresh.
class FrameLosses {
 public:
  FrameLosses(std::uint32_t every, std::uint64_t seed) : every_(every), rng_(seed) {}
  bool due(std::uint32_t cycle) const { return every_ != 0 && cycle % every_ == every_ - 1; }
  void lose_one(const Readings& before, Devices& d) {
    const auto k = static_cast<int>(rng_() % 14);
    if (k < 12) {
      d.drives[k / 6][k % 6].reading = before.drives[k / 6][k % 6];
      d.drives[k / 6][k % 6].reading.fresh = false;
    } else {
      d.ft[k - 12].reading = before.ft[k - 12];
    }
  }

 private:
  std::uint32_t every_;
  std::mt19937_64 rng_;
};

// The pad point in the object frame: its drift from where the grasp began is the slip.
Vec3 pad_in_object(const Plant& plant, int i, const double* y) {
  const Pose o = plant.object_pose(y);
  return num::transpose_times(o.rotation, plant.pad_pose(i, y).origin - o.origin);
}

double norm(const Vec3& v) {
  return std::sqrt(num::dot(v, v));
}

// The normal force the controller aims at: the plan's (made with the constant f_I0) under the paper's
// law, the grasp-force profile's f_N* under the regulation (planner/plan_grasp_force.hpp).
std::array<std::vector<double>, 2> planned_normal_forces(const planner::PlanDirectory& plan,
                                                         const planner::PlanScenario& scenario, bool regulated) {
  if (!regulated) return {plan.trajectory.column("r1_fN"), plan.trajectory.column("r2_fN")};
  return planner::plan_grasp_force(*scenario.task_model(), scenario.grasp()->admittance, plan.period_s,
                                   [&](const std::string& name) { return plan.trajectory.column(name); })
      .normal_N;
}

// One row of sil.csv: the plant's contact forces, slip and object against the plan, the controller's
// mode, sample and measured force, the joints and their torques.
class Recorder {
 public:
  // com_offset: the plant's centre of mass in the planned object frame (the planned one: zero).
  Recorder(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario, const Vec3& com_offset,
           bool regulated)
      : plan_s_(plan.trajectory.column("s")),
        plan_fN_(planned_normal_forces(plan, scenario, regulated)),
        path_(scenario.task_model()->object_path()),
        com_offset_(com_offset) {}

  // The support is removed: the slip is measured from here.
  void release(const Plant& plant, const double* y) {
    released_ = true;
    for (int i = 0; i < 2; ++i) slip_origin_[i] = pad_in_object(plant, i, y);
  }

  SilSample sample(const Plant& plant, const double* y, double t, const control::FixedController& c,
                   const std::array<std::array<double, 6>, 2>& tau) {
    SilSample x{};
    x.t = t;
    x.mode = static_cast<int>(c.mode());
    x.sample = c.sample();
    const Pose obj = plant.object_pose(y);
    for (int k = 0; k < 3; ++k) x.object[k] = obj.origin[k];
    const std::size_t k = std::min<std::size_t>(x.sample, plan_s_.size() - 1);
    const Vec3 planned_point = obj.origin - obj.rotation * com_offset_;  // where the plan's centre of mass is
    x.object_error = released_ ? norm(planned_point - planned_position(k)) : 0.0;
    for (int i = 0; i < 2; ++i) {
      const ContactState contact = plant.contact(i, y);
      x.fN[i] = contact.normal_force_N;
      x.fT[i] = contact.tangential_force_N;
      x.penetration[i] = contact.penetration_m;
      x.fN_measured[i] = num::to_double(c.robot(i).normal_force);
      x.fN_planned[i] = plan_fN_[i][k];
      x.correction[i] = num::to_double(c.grasp_force(i).penetration_correction);
      const Vec3 d = pad_in_object(plant, i, y) - slip_origin_[i];
      const Vec3 normal = plant.setup().object.faces[i].rotation.col(0);
      x.slip[i] = released_ ? norm(d - num::scale(num::dot(d, normal), normal)) : 0.0;
      for (int j = 0; j < 6; ++j) x.q[i][j] = y[i * Plant::kRobotStates + j], x.tau[i][j] = tau[i][j];
    }
    return x;
  }

 private:
  // The plan's object position at sample k, kept for the ticks that stay on one sample (the press
  // and the hold).
  const Vec3& planned_position(std::size_t k) {
    if (k != planned_sample_) planned_sample_ = k, planned_position_ = path_.kinematics(plan_s_[k]).r;
    return planned_position_;
  }

  std::vector<double> plan_s_;
  std::size_t planned_sample_ = static_cast<std::size_t>(-1);
  Vec3 planned_position_{};
  std::array<std::vector<double>, 2> plan_fN_;
  const path::ObjectPath& path_;
  Vec3 com_offset_;
  bool released_ = false;
  Vec3 slip_origin_[2]{};
};

// The controller's configuration, inputs and outputs of every cycle (firmware/app/replay.hpp). Each
// record is copied as the cycle made it, its padding zero (value-initialised), so that a recording
// repeats byte for byte.
class ReplayRecorder {
 public:
  void record(const control::FixedCycleInputs& in, const control::FixedCycleOutputs& out) {
    append(inputs_, &in, sizeof(in));
    append(outputs_, &out, sizeof(out));
    ++cycles_;
  }
  std::vector<std::uint8_t> recording(const control::FixedControllerConfig& config) const {
    std::vector<std::uint8_t> bytes(app::replay_size(cycles_), 0);
    app::write_replay_header(cycles_, bytes.data());
    std::memcpy(bytes.data() + app::replay_config_offset(), &config, sizeof(config));
    for (std::uint32_t n = 0; n < cycles_; ++n) {
      std::memcpy(bytes.data() + app::replay_inputs_offset(n), inputs_.data() + n * sizeof(control::FixedCycleInputs),
                  sizeof(control::FixedCycleInputs));
      std::memcpy(bytes.data() + app::replay_outputs_offset(cycles_, n),
                  outputs_.data() + n * sizeof(control::FixedCycleOutputs), sizeof(control::FixedCycleOutputs));
    }
    return bytes;
  }

 private:
  static void append(std::vector<std::uint8_t>& to, const void* record, std::size_t size) {
    const auto* b = static_cast<const std::uint8_t*>(record);
    to.insert(to.end(), b, b + size);
  }
  std::vector<std::uint8_t> inputs_, outputs_;
  std::uint32_t cycles_ = 0;
};

// The drives' torque commands, motor side, as the plant's joint torques: as the drives deliver
// them, with their scale error and ripple (SilOptions).
std::array<std::array<double, 6>, 2> joint_torques(const Plant& plant, const double* y, const Devices& devices,
                                                   const SilOptions& opt) {
  std::array<std::array<double, 6>, 2> tau{};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      const double G = plant.setup().robots[r].gear_ratio[j];
      const double ripple = opt.torque_ripple != 0 ? opt.torque_ripple * std::sin(G * plant.motor_angle(r, j, y)) : 0.0;
      tau[r][j] =
          num::to_double(devices.drives[r][j].last.torque) * G * (1 + opt.torque_scale_error[r][j]) * (1 + ripple);
    }
  return tau;
}

// The what-if variations of SilOptions, checked.
void vary(PlantSetup& setup, const SilOptions& opt) {
  if (opt.friction_coefficient) {
    if (!(*opt.friction_coefficient >= 0)) throw std::invalid_argument("sil: the friction coefficient must be >= 0");
    setup.contact.friction.mu = *opt.friction_coefficient;
  }
  if (opt.object_mass_kg) {
    if (!(*opt.object_mass_kg > 0)) throw std::invalid_argument("sil: the object's mass must be > 0 kg");
    const double ratio = *opt.object_mass_kg / setup.object.mass_kg;
    for (auto& row : setup.object.inertia_kg_m2.m)
      for (double& x : row) x *= ratio;
    setup.object.mass_kg = *opt.object_mass_kg;
  }
  if (!(opt.object_inertia_scale > 0)) throw std::invalid_argument("sil: the object's inertia scale must be > 0");
  if (opt.object_inertia_scale != 1)
    for (auto& row : setup.object.inertia_kg_m2.m)
      for (double& x : row) x *= opt.object_inertia_scale;
  for (auto& face : setup.object.faces) face.origin = face.origin - opt.com_offset_m;  // faces seen from the COM
  if (opt.contact_stiffness_N_m) {
    if (!(*opt.contact_stiffness_N_m > 0)) throw std::invalid_argument("sil: the contact stiffness must be > 0 N/m");
    setup.contact.stiffness_N_m = *opt.contact_stiffness_N_m;
  }
  const SilOptions::DriveFault& f = opt.drive_fault;
  if (f.robot >= 0 && (f.robot > 1 || f.joint < 0 || f.joint > 5 || !(f.at_s >= 0)))
    throw std::invalid_argument("sil: an injected drive fault needs robot 1 or 2, joint 1 to 6 and a time >= 0");
}

// Cycle n's encoder and F/T readings into the devices, one frame lost if this cycle loses one.
void sample_sensors(const Plant& plant, const double* y, std::uint32_t n, EncoderModel& encoders, FtSensorModel& ft,
                    FrameLosses& losses, Devices& devices) {
  std::optional<Readings> before;  // kept only in a cycle that loses a frame
  if (losses.due(n)) before.emplace(devices);
  for (int r = 0; r < 2; ++r) {
    encoders.sample(plant, r, y, devices.drives[r]);
    ft.sample(plant, r, y, n, devices.ft[r]);
  }
  if (before) losses.lose_one(*before, devices);
}

bool finished(control::Mode mode) {
  return mode == control::Mode::fault_hold || mode == control::Mode::quick_stop || mode == control::Mode::refused;
}

// --time-limit, on the wall clock: a run that would take longer stops with a refusal naming it.
void require_within_time_limit(std::chrono::steady_clock::time_point wall0, double limit_s, double t_s) {
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() > limit_s)
    throw io::InputError("--time-limit: " + io::shortest_text(limit_s) + " s reached at t = " + io::shortest_text(t_s) +
                         " s of simulated time");
}

// The plant as it truly is in this run (geometric errors, what-if variations), recorded in `run`.
PlantSetup true_plant(const planner::PlanScenario& scenario, const SilOptions& opt, scenario::PlantModel model,
                      RunFacts& run) {
  const scenario::Scenario& grasp = *scenario.grasp();
  run.geometric_error_m = opt.geometric_error_m >= 0 ? opt.geometric_error_m : grasp.sil.geometric_error_m;
  run.plant = model == scenario::PlantModel::realistic ? "realistic" : "ideal";
  run.error_seed = opt.error_seed;
  run.grasp_control =
      opt.grasp_control.value_or(grasp.grasp_control.law) == scenario::GraspControlLaw::paper ? "paper" : "regulated";
  PlantSetup setup = plant_setup(scenario, model);
  perturb(setup, run.geometric_error_m, opt.error_seed);
  vary(setup, opt);
  run.friction_coefficient = setup.contact.friction.mu, run.object_mass_kg = setup.object.mass_kg;
  const SilOptions::DriveFault& fault = opt.drive_fault;
  if (fault.robot >= 0)
    run.injected_drive_fault = "robot " + std::to_string(fault.robot + 1) + " joint " +
                               std::to_string(fault.joint + 1) + " from t = " + std::to_string(fault.at_s) + " s";
  return setup;
}

}  // namespace

// Lockstep: at every 400 µs tick the sensors sampled, one controller cycle through the hal devices,
// its torques held on the plant until the next tick; the object released from its support once the
// controller follows the table. Ends after hold_s holding at the end, at a fault or the time limit.
SilResult run_sil(const planner::PlanDirectory& plan, const SilOptions& opt) {
  return run_sil(plan, planner::PlanScenario(plan), opt);
}

SilResult run_sil(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario, const SilOptions& opt) {
  auto say = [&](const std::string& m) {
    if (opt.progress) opt.progress(m);
  };
  if (!scenario.grasp()) throw std::invalid_argument("sil needs a cooperative-grasping scenario");
  const scenario::Scenario& grasp = *scenario.grasp();
  const scenario::PlantModel model = opt.plant.value_or(grasp.sil.plant);
  control_setup::ControllerSettings settings;
  settings.grasp_control_law = opt.grasp_control;
  settings.gear_deflection = model == scenario::PlantModel::realistic;  // a rigid plant has none to lead
  ControllerUnderTest cut(plan, scenario, settings);
  control::FixedController& controller = cut.controller();

  RunFacts run;
  run.period_s = cut.config().period_us * 1e-6;
  const PlantSetup setup = true_plant(scenario, opt, model, run);
  const SilOptions::DriveFault& fault = opt.drive_fault;
  Plant plant(setup);
  plant.set_object_supported(true);
  const std::vector<double> y0 = initial_state(setup, scenario, cut.table());
  // The robots hold themselves against gravity when the run begins; the realistic plant's commands
  // reach the drives a cycle late (the bus exchange), so the first one applies from the second tick.
  std::array<std::array<double, 6>, 2> pending = holding_torques(plant, y0.data());
  plant.set_applied_torques(pending, 0);
  const bool late = model == scenario::PlantModel::realistic;
  Integrator integ(plant, y0, opt.integration_tolerance);

  Devices devices;
  SensorSettings sensors = opt.sensors;
  sensors.ft_noise_N = opt.ft_noise_N ? *opt.ft_noise_N : grasp.sil.ft_noise_N;
  FtSensorModel ft(sensors, run.period_s);
  EncoderModel encoders(sensors);
  FrameLosses losses(opt.lost_frame_every, opt.lost_frame_seed);
  Recorder recorder(plan, scenario, opt.com_offset_m, run.grasp_control == "regulated");
  SilResult res;
  std::vector<RootEvent> events;
  ReplayRecorder replay;
  double hold_left = opt.hold_s;
  int last_mode = -1;
  const auto wall0 = std::chrono::steady_clock::now();
  for (std::uint32_t n = 0; integ.time() < opt.time_limit_s; ++n) {
    const double* y = integ.state();
    if (fault.robot >= 0 && integ.time() >= fault.at_s) devices.drives[fault.robot][fault.joint].fault = true;
    sample_sensors(plant, y, n, encoders, ft, losses, devices);
    app::run_cycle(devices.hardware, controller,
                   [&](const control::FixedCycleInputs& in, const control::FixedCycleOutputs& out) {
                     if (opt.record_replay) replay.record(in, out);
                   });
    const std::array<std::array<double, 6>, 2> tau = joint_torques(plant, y, devices, opt);
    plant.set_joint_torques(late ? pending : tau, integ.time());
    pending = tau;

    const control::Mode mode = controller.mode();
    if (static_cast<int>(mode) != last_mode) {
      say("t = " + std::to_string(integ.time()).substr(0, 6) + " s: " + control::describe(mode));
      last_mode = static_cast<int>(mode);
    }
    if (!run.released && (mode == control::Mode::follow || mode == control::Mode::hold_end)) {
      run.released = true, run.t_release = integ.time();
      plant.set_object_supported(false);
      recorder.release(plant, y);
    }
    res.samples.push_back(recorder.sample(plant, y, integ.time(), controller, tau));
    if (mode == control::Mode::hold_end) {
      if (hold_left <= 0) break;  // --hold 0 ends at the table's end, not before the motion
      hold_left -= run.period_s;
    }
    if (finished(mode)) break;
    if (n % 250 == 0) require_within_time_limit(wall0, opt.wall_time_limit_s, integ.time());
    integ.advance_to((n + 1) * run.period_s, events);
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (opt.record_replay) res.replay = replay.recording(cut.config());
  res.summary =
      summarize(res.samples, grasp, run, plan.dir, controller, integ, static_cast<int>(events.size()), res.held);
  return res;
}

}  // namespace cograsp::sim
