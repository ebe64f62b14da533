// The admittance a plan is made and run with (task/admittance_choice.hpp): the scenario's, or for
// `admittance: auto` the one chosen from the plan's configurations. `plan` records it in plan.json;
// PlanScenario(PlanDirectory) gives it back to the table compiler and the SIL bench.
#pragma once

#include <nlohmann/json.hpp>

#include "planner_host/planner/plan_grasp_force.hpp"
#include "planner_host/task/admittance_choice.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

// The contact loop's parameters of a scenario: its period, regulation, pad and friction at f_I0.
task::ContactLoopParameters contact_loop_parameters(const scenario::Scenario& scenario);

// Both robots' contact loops at the given configurations (the position-loop gains at the scenario's
// initial_q, as control_setup makes them). Throws io::InputError naming the drive file when a joint
// has no gear stiffness (the loop's model needs the elastic gears).
std::vector<task::ContactLoop> contact_loops(const task::TaskModel& model,
                                             const std::vector<task::Configuration>& configurations);

// The choice over 9 configurations spread along the plan (its trajectory.csv columns r1_q1 ...).
task::AdmittanceChoice plan_admittance(const task::TaskModel& model, const ColumnSource& column);

// plan.json's "admittance": the values used, who chose them and, when chosen, why.
nlohmann::json admittance_json(const scenario::AdmittanceSettings& used, const task::AdmittanceChoice* choice,
                               double time_s);

// The admittance plan.json records (its "admittance" block), for a scenario with `admittance: auto`;
// throws io::InputError naming the file and field when it is missing or not 6 positive numbers each.
scenario::AdmittanceSettings recorded_admittance(const nlohmann::json& plan, const std::string& plan_file,
                                                 const scenario::AdmittanceSettings& scenario_admittance);

}  // namespace cograsp::planner
