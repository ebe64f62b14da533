// A plan's grasp-force profile (task/grasp_force_profile.hpp) from its trajectory columns: the
// contacts' f_N and f_T, and Λ_E,11 at every sample's q_d from the robots' chains. `plan` reports it
// in plan.json, the table compiler writes it into the table, the SIL bench holds f_N against it.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner_host/task/grasp_force_profile.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

// `column(name)` returns a trajectory.csv column by its name (r1_fN, r2_q3, ...).
using ColumnSource = std::function<std::vector<double>(const std::string& name)>;

// `admittance`: the one the plan runs with (plan_admittance.hpp), not necessarily the scenario's.
task::GraspForceProfile plan_grasp_force(const task::TaskModel& model, const scenario::AdmittanceSettings& admittance,
                                         double period_s, const ColumnSource& column);

// plan.json's "grasp_force": ranges of f_I*, f_N* and Δx, the margins with and without the profile.
nlohmann::json grasp_force_json(const task::GraspForceProfile& profile, double time_s);

}  // namespace cograsp::planner
