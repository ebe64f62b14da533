#include "planner_host/planner/plan_admittance.hpp"

#include <chrono>
#include <cmath>

#include "planner_host/io/input_error.hpp"

namespace cograsp::planner {
namespace {

constexpr int kConfigurationsPerRobot = 9;  // spread over the plan, its first and last sample included

std::vector<double> positive_six(const nlohmann::json& block, const char* key, const std::string& file) {
  std::string field = "admittance.";
  field.append(key);
  if (!block.contains(key) || !block[key].is_array() || block[key].size() != 6)
    throw io::input_error(file, 0, field,
                          "must be 6 numbers (the scenario says admittance: auto, and plan writes the chosen values "
                          "here: plan again?)");
  std::vector<double> v;
  for (const nlohmann::json& x : block[key]) {
    if (!x.is_number() || !(x.get<double>() > 0) || !std::isfinite(x.get<double>()))
      throw io::input_error(file, 0, field, "must be 6 finite numbers > 0, got " + x.dump());
    v.push_back(x.get<double>());
  }
  return v;
}

}  // namespace

task::ContactLoopParameters contact_loop_parameters(const scenario::Scenario& s) {
  task::ContactLoopParameters p;
  p.period_s = s.planner.period_s;
  p.regulation_bandwidth_hz =
      s.grasp_control.law == scenario::GraspControlLaw::regulated ? s.grasp_control.bandwidth_hz : 0.0;
  p.contact_stiffness_N_m = s.sil.contact_stiffness_N_m;
  p.contact_damping_N_s_m = s.sil.contact_damping_N_s_m;
  p.tangential_stiffness_N_m = s.sil.bristle_stiffness_per_m * s.contact.grasp_force_N;
  p.tangential_damping_N_s_m = s.sil.bristle_damping_s_per_m * s.contact.grasp_force_N;
  return p;
}

std::vector<task::ContactLoop> contact_loops(const task::TaskModel& model,
                                             const std::vector<task::Configuration>& configurations) {
  const task::ContactLoopParameters parameters = contact_loop_parameters(model.scenario());
  std::vector<task::ContactLoop> loops;
  for (int r = 0; r < 2; ++r) {
    const task::RobotKinematics& robot = model.robot(r);
    const std::array<task::DriveLoop, 6> drives = task::elastic_drives(
        robot.setup(),
        "admittance: auto models each joint's elastic gear: give its stiffness (or the scenario's admittance values)");
    for (const task::Configuration& c : configurations)
      loops.emplace_back(robot.chain(), drives, c[static_cast<std::size_t>(r)], robot.initial_q(), parameters);
  }
  return loops;
}

task::AdmittanceChoice plan_admittance(const task::TaskModel& model, const ColumnSource& column) {
  std::array<std::array<std::vector<double>, 6>, 2> q;
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j)
      q[r][j] = column({'r', static_cast<char>('1' + r), '_', 'q', static_cast<char>('1' + j)});
  const std::size_t n = q[0][0].size();
  std::vector<task::Configuration> configurations(kConfigurationsPerRobot);
  for (int c = 0; c < kConfigurationsPerRobot; ++c) {
    const std::size_t k = (n - 1) * static_cast<std::size_t>(c) / (kConfigurationsPerRobot - 1);
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) configurations[static_cast<std::size_t>(c)][r][j] = q[r][j][k];
  }
  return task::choose_admittance(contact_loops(model, configurations), model.scenario().admittance);
}

nlohmann::json admittance_json(const scenario::AdmittanceSettings& a, const task::AdmittanceChoice* choice,
                               double time_s) {
  nlohmann::json out = {{"chosen_by", choice ? "planner" : "scenario"}, {"k_M", a.k_M}, {"xi", a.xi}, {"K_E", a.K_E}};
  if (choice) {
    const auto mode = [](const task::Mode& m) {
      return std::isfinite(m.damping_ratio)
                 ? nlohmann::json{{"damping_ratio", m.damping_ratio}, {"frequency_hz", m.frequency_hz}}
                 : nlohmann::json(nullptr);  // the scenario's own axis chosen: nothing moved
    };
    out["contact_loop"] = {{"least_damped_moved_pole", mode(choice->mode)},
                           {"scenario_least_damped_moved_pole", mode(choice->scenario_mode)},
                           {"required_damping_ratio", task::kAdmittanceDampingMin},
                           {"normal_damping_over_scenario", choice->drift_factor},
                           {"candidates_tried", choice->candidates_tried},
                           {"time_s", time_s}};
  }
  return out;
}

scenario::AdmittanceSettings recorded_admittance(const nlohmann::json& plan, const std::string& file,
                                                 const scenario::AdmittanceSettings& base) {
  if (!plan.contains("admittance") || !plan["admittance"].is_object())
    throw io::input_error(file, 0, "admittance",
                          "missing: the scenario says admittance: auto and the plan records the chosen values (plan "
                          "again?)");
  const nlohmann::json& block = plan["admittance"];
  scenario::AdmittanceSettings a = base;
  const std::vector<double> k_M = positive_six(block, "k_M", file), xi = positive_six(block, "xi", file);
  for (int i = 0; i < 6; ++i) a.k_M[i] = k_M[static_cast<std::size_t>(i)], a.xi[i] = xi[static_cast<std::size_t>(i)];
  return a;
}

}  // namespace cograsp::planner
