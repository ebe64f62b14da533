#include "sim/bench/sil_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "planner_host/io/files.hpp"
#include "planner_host/io/finite_json.hpp"

namespace cograsp::sim {
namespace {

// An object off its planned path by more than this has been dropped.
constexpr double kDroppedPoseError_m = 0.05;

struct ContactForces {
  nlohmann::json contacts = nlohmann::json::array();
  double out_of_band_s = 0, slip_max_m = 0;
  double tracking_error_max = 0;  // max |f_N − f_N*| / f_N* while carried
  double correction_max_m = 0;    // max |δ| over the whole run
};

// Per contact, over the carried part of the run: f_N's range and time outside the band; the slip.
ContactForces contact_forces(const std::vector<SilSample>& samples, double lo, double hi, const RunFacts& run) {
  ContactForces c;
  for (int i = 0; i < 2; ++i) {
    double fmin = INFINITY, fmax = -INFINITY, outside = 0, tracking = 0;
    for (const SilSample& x : samples) {
      c.correction_max_m = std::max(c.correction_max_m, std::abs(x.correction[i]));
      if (x.t < run.t_release || !run.released) continue;
      if (x.fN_planned[i] > 0) tracking = std::max(tracking, std::abs(x.fN[i] - x.fN_planned[i]) / x.fN_planned[i]);
      fmin = std::min(fmin, x.fN[i]), fmax = std::max(fmax, x.fN[i]);
      outside += (x.fN[i] < lo || x.fN[i] > hi) ? run.period_s : 0.0;
      c.slip_max_m = std::max(c.slip_max_m, x.slip[i]);
    }
    c.out_of_band_s = std::max(c.out_of_band_s, outside);
    c.tracking_error_max = std::max(c.tracking_error_max, tracking);
    // No carried part (the object was never released): no range, said as null rather than ±inf.
    const nlohmann::json lowest = std::isfinite(fmin) ? nlohmann::json(fmin) : nlohmann::json(nullptr);
    const nlohmann::json highest = std::isfinite(fmax) ? nlohmann::json(fmax) : nlohmann::json(nullptr);
    c.contacts.push_back({{"robot", i + 1},
                          {"fN_min", lowest},
                          {"fN_max", highest},
                          {"fN_out_of_bounds_s", outside},
                          {"fN_tracking_error_max", tracking}});
  }
  return c;
}

}  // namespace

nlohmann::json summarize(const std::vector<SilSample>& samples, const scenario::Scenario& grasp, const RunFacts& run,
                         const std::string& plan_dir, const control::FixedController& controller,
                         const Integrator& integ, int contact_events, bool& held) {
  const double lo = grasp.contact.normal_force_min_N, hi = grasp.contact.normal_force_max_N;
  const ContactForces forces = contact_forces(samples, lo, hi, run);
  double pose_error_max = 0;
  for (const SilSample& x : samples) pose_error_max = std::max(pose_error_max, x.object_error);
  const bool lost_contact = run.released && std::any_of(samples.begin(), samples.end(), [&](const SilSample& x) {
                              return x.t > run.t_release && (x.fN[0] <= 0 || x.fN[1] <= 0);
                            });
  const bool dropped = lost_contact || pose_error_max > kDroppedPoseError_m;
  const double slip_threshold = grasp.sil.slip_threshold_m;
  const control::FaultRecord& f = controller.fault();
  nlohmann::json summary = {
      {"scenario", grasp.name},
      {"geometric_error_m", run.geometric_error_m},
      {"error_seed", run.error_seed},
      {"plan", plan_dir},
      {"contacts", forces.contacts},
      {"fN_band_N", {lo, hi}},
      {"fN_out_of_bounds_s", forces.out_of_band_s},
      {"fN_tracking_error_max", forces.tracking_error_max},
      {"grasp_control", {{"law", run.grasp_control}, {"correction_max_m", forces.correction_max_m}}},
      {"slip_max_m", forces.slip_max_m},
      {"slip_threshold_m", slip_threshold},
      {"dropped", dropped},
      {"object_pose_error_max_m", pose_error_max},
      {"final_mode", control::describe(controller.mode())},
      {"fault", control::describe(f.fault)},
      {"simulated_s", integ.time()},
      {"wall_s", run.wall_s},
      {"realtime_factor", integ.time() / run.wall_s},
      {"rhs_evaluations", integ.rhs_evaluations()},
      {"integrator_steps", integ.steps()},
      {"newton_factorizations", integ.setups()},
      {"contact_events", contact_events},
      {"plant",
       {{"model", run.plant},
        {"friction_coefficient", run.friction_coefficient},
        {"object_mass_kg", run.object_mass_kg},
        {"injected_drive_fault", run.injected_drive_fault}}}};
  held = run.released && !dropped && forces.slip_max_m < slip_threshold && f.fault == control::Fault::none &&
         controller.mode() == control::Mode::hold_end;
  summary["grasp_held"] = held;
  return summary;
}

void write_sil(const std::string& dir, const SilResult& r) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv.precision(9);
  csv << "t,mode,sample";
  for (int i = 1; i <= 2; ++i)
    csv << ",r" << i << "_fN,r" << i << "_fN_measured,r" << i << "_fN_planned,r" << i << "_fT,r" << i
        << "_penetration,r" << i << "_slip,r" << i << "_correction";
  csv << ",object_x,object_y,object_z,object_error";
  for (int i = 1; i <= 2; ++i)
    for (const char* w : {"q", "tau"})
      for (int j = 1; j <= 6; ++j) csv << ",r" << i << "_" << w << j;
  csv << "\n";
  for (const SilSample& x : r.samples) {
    csv << x.t << "," << x.mode << "," << x.sample;
    for (int i = 0; i < 2; ++i)
      csv << "," << x.fN[i] << "," << x.fN_measured[i] << "," << x.fN_planned[i] << "," << x.fT[i] << ","
          << x.penetration[i] << "," << x.slip[i] << "," << x.correction[i];
    csv << "," << x.object[0] << "," << x.object[1] << "," << x.object[2] << "," << x.object_error;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 6; ++j) csv << "," << x.q[i][j];
      for (int j = 0; j < 6; ++j) csv << "," << x.tau[i][j];
    }
    csv << "\n";
  }
  io::write_file_atomically(dir + "/sil.csv", csv.str());
  if (!r.replay.empty()) io::write_file_atomically(dir + "/replay.bin", std::string(r.replay.begin(), r.replay.end()));
  io::write_file_atomically(dir + "/summary.json", io::finite_dump(r.summary, dir + "/summary.json"));
}

}  // namespace cograsp::sim
