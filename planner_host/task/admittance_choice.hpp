// `admittance: auto` (issue 20, item 4): the normal axis's mass chosen for a plan. The geometric
// error of uncalibrated robots moves each pad's face at a rate ė as the object turns, and the
// admittance's damper answers with d₁ė, d₁ = 2ξ₁√(k₁ k_M,1 Λ_E,11) (docs/controller.md): the lighter
// the normal axis, the less force the drift costs. A lighter axis also takes damping from the robot's
// loop in contact (its gears ring against the pad). So the choice is the smallest k_M,1 whose contact
// loop (contact_loop.hpp), at every configuration spread over the plan, has no pole damped less than
// ζ_min that the scenario's own axis does not have as well (the robot's own modes, which no
// admittance moves, may be less damped). ξ₁, the other axes and K_E stay as the scenario has them:
// a lower ξ₁ moves the ringing to a slower mode the plan excites more, which the model's damping
// ratio alone does not judge, and k₁ leaves the regulation's loop as fast (its gain scales with
// 1/k₁); both measured, docs/controller.md.
#pragma once

#include <vector>

#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/contact_loop.hpp"

namespace cograsp::task {

struct AdmittanceChoice {
  scenario::AdmittanceSettings admittance;  // the chosen: k_M,1 changed
  Mode mode;                                // the least damped pole it moved, over the configurations
  Mode scenario_mode;                       // the scenario's pole of lowest damping that the choice moved
  double drift_factor = 0;                  // d₁ of the choice over the scenario's: √(k_M,1 / k_M,1)
  int candidates_tried = 0;
};

// Below it the SIL's nominal fast plan rang out of its 10 % tracking bound (docs/controller.md:
// the contact loop's least damped pole against the measured runs, 0.064 in, 0.050 and below out).
constexpr double kAdmittanceDampingMin = 0.06;

// The candidates: k_M,1 from 0.3 by 0.05 below the scenario's own, then the scenario's (which
// always qualifies), the lightest first. Throws std::invalid_argument without configurations.
AdmittanceChoice choose_admittance(const std::vector<ContactLoop>& configurations,
                                   const scenario::AdmittanceSettings& scenario_admittance);

// Whether the candidate's poles add none damped below ζ_min to the scenario's (a pole within 1 % of
// one of the scenario's and no less damped is the same pole).
bool keeps_damping(const std::vector<std::complex<double>>& candidate,
                   const std::vector<std::complex<double>>& scenario, double damping_min);

}  // namespace cograsp::task
