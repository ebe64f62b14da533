// The software-in-the-loop run: the plant (sim/plant) integrated by ARKODE between 400 µs ticks, and
// at every tick the sensors sampled, the very firmware controller (fixed point, FixedController)
// run through the simulation backend of hal/, and its torques held until the next tick.
//
// The robots start with their pads touching the object's faces at the path's start; the object
// rests on a support until the controller starts following the table, then only the grasp holds it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner_host/planner/plan_dir.hpp"
#include "sim/bench/sensor_models.hpp"
#include "sim/plant/plant.hpp"

namespace cograsp::sim {

// The seed of the geometric errors when none is given: that of every run before seeds could be.
constexpr std::uint64_t kDefaultErrorSeed = 20261214;
// SilOptions::integration_tolerance taken from a user: below, double's rounding decides; above, the
// run is no longer converged where the summary looks (docs/sil.md, Speed).
constexpr double kIntegrationToleranceMin = 1e-12, kIntegrationToleranceMax = 1e-4;

struct SilOptions {
  double hold_s = 0.3;                  // simulated after the table's end
  double time_limit_s = 10;             // the whole run at most
  double wall_time_limit_s = 3600;      // wall clock: beyond it io::InputError names --time-limit
  double integration_tolerance = 1e-6;  // relative; the absolute ones scale with it (integrator.hpp)
  // Geometric errors of the plant's robots against the controller's model (initial_state.hpp:
  // perturb); negative: the scenario's sil.geometric_error_m. The paper's robots were off by up
  // to 10 mm.
  double geometric_error_m = -1;
  std::uint64_t error_seed = kDefaultErrorSeed;  // draws the errors' directions (perturb)
  SensorSettings sensors;                        // the F/T noise comes from the scenario's sil section
  std::optional<double> ft_noise_N;              // instead of the scenario's sil.ft_noise_N
  // What-if variations of the plant against the plan's scenario (none when unset).
  std::optional<double> friction_coefficient;   // the contacts' own μ
  std::optional<double> object_mass_kg;         // the inertia scales with it (the same box, denser)
  double object_inertia_scale = 1;              // and by this on top (another distribution of its mass)
  std::optional<double> contact_stiffness_N_m;  // the pads' and sensors' compliance
  num::Vec3<double> com_offset_m{};             // the true centre of mass off the one planned, object frame
  // Every lost_frame_every cycles (0: never) one frame does not arrive: a drive's feedback or an F/T
  // sample, which device drawn from lost_frame_seed; the controller sees the previous one again.
  std::uint32_t lost_frame_every = 0;
  std::uint64_t lost_frame_seed = 1;
  // The drives' torque: the commanded one times (1 + scale error) per drive, times
  // (1 + ripple sin(motor angle)): one ripple period per motor turn.
  std::array<std::array<double, 6>, 2> torque_scale_error{};
  double torque_ripple = 0;
  struct DriveFault {
    int robot = -1, joint = -1;  // robot < 0: none
    double at_s = 0;             // simulated time from which the drive reports a fault
  } drive_fault;
  std::optional<scenario::GraspControlLaw> grasp_control;  // instead of the scenario's grasp_control law
  std::optional<scenario::PlantModel> plant;               // instead of the scenario's sil.plant
  bool record_replay = false;  // keep the controller's inputs and outputs (SilResult::replay)
  std::function<void(const std::string&)> progress;
};

struct SilSample {
  double t;
  int mode;
  unsigned sample;
  double fN[2], fN_measured[2], fT[2], penetration[2], slip[2];
  double fN_planned[2];  // f_N* of the table sample in use
  double correction[2];  // the grasp-force regulation's δ (m)
  double object[3];
  double object_error;
  double q[2][6], tau[2][6];
};

struct SilResult {
  std::vector<SilSample> samples;
  nlohmann::json summary;
  bool held = false;                 // no drop, slip below the threshold, no fault
  std::vector<std::uint8_t> replay;  // firmware/app/replay.hpp, when recorded
};

// The plant of a cooperative-grasping scenario: its robots as the model has them (drive torque
// limits from the scenario), the box and its faces, the contact of the scenario's `sil` section; the
// realistic plant also the drives' torque loops (800 Hz where the drive file gives none) and the
// gears' elasticity from the drive files (io::InputError naming the file when a joint has none).
PlantSetup plant_setup(const planner::PlanScenario& scenario, scenario::PlantModel model);

SilResult run_sil(const planner::PlanDirectory& plan, const SilOptions& options);
// The same with the plan's scenario already read (a campaign reads it once for all its runs: a
// fifth of a moderate run's time went to reading it).
SilResult run_sil(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario, const SilOptions& options);

// sil.csv and summary.json into dir, atomically; replay.bin too when recorded.
void write_sil(const std::string& dir, const SilResult& result);

}  // namespace cograsp::sim
