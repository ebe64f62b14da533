// What a SIL run shows: the forces while carrying, the slip, whether the object dropped, the path
// error, the controller's final mode and fault, and the integrator's effort; and its files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "firmware/control/fixed_controller.hpp"
#include "sim/bench/sil_bench.hpp"
#include "sim/plant/integrator.hpp"

namespace cograsp::sim {

struct RunFacts {
  bool released = false;  // the support was removed: only the grasp holds the object
  double t_release = 0;
  double period_s = 0;
  double geometric_error_m = 0;
  std::uint64_t error_seed = 0;
  double wall_s = 0;
  double friction_coefficient = 0, object_mass_kg = 0;  // the plant's
  std::string injected_drive_fault;                     // empty: none
  std::string grasp_control;                            // the controller's law: paper or regulated
  std::string plant;                                    // ideal or realistic
};

// The summary (summary.json) and whether the grasp held: released, no drop (contact lost or the
// object off its path by more than 5 cm), slip below the threshold, no fault, ended holding.
nlohmann::json summarize(const std::vector<SilSample>& samples, const scenario::Scenario& grasp, const RunFacts& run,
                         const std::string& plan_dir, const control::FixedController& controller,
                         const Integrator& integrator, int contact_events, bool& held);

}  // namespace cograsp::sim
