#include "planner_host/planner/plan_grasp_force.hpp"

#include <algorithm>

#include "planner_host/task/task_inertia.hpp"

namespace cograsp::planner {

task::GraspForceProfile plan_grasp_force(const task::TaskModel& model, const scenario::AdmittanceSettings& admittance,
                                         double period_s, const ColumnSource& column) {
  std::array<task::ContactSeries, 2> contacts;
  for (int r = 0; r < 2; ++r) {
    const auto name = [r](const char* what, int joint) {
      std::string n{'r', static_cast<char>('1' + r), '_'};
      n.append(what);
      if (joint > 0) n.push_back(static_cast<char>('0' + joint));
      return n;
    };
    task::ContactSeries& c = contacts[r];
    c.normal_N = column(name("fN", 0));
    c.tangential_N = column(name("fT", 0));
    std::array<std::vector<double>, 6> q;
    for (int j = 0; j < 6; ++j) q[j] = column(name("q", j + 1));
    c.task_mass_kg.resize(c.normal_N.size());
    for (std::size_t k = 0; k < c.task_mass_kg.size(); ++k) {
      std::array<double, 6> qk{};
      for (int j = 0; j < 6; ++j) qk[j] = q[j][k];
      const double sigma = task::inverse_root_task_inertia(model.robot(r).chain(), qk)[0];
      c.task_mass_kg[k] = 1 / (sigma * sigma);
    }
  }
  return task::grasp_force_profile(task::grasp_force_model(model.scenario(), admittance), period_s, contacts);
}

nlohmann::json grasp_force_json(const task::GraspForceProfile& g, double time_s) {
  const auto range = [](const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return nlohmann::json::array({*lo, *hi});
  };
  const auto margins = [](const task::ForceMargins& m) {
    return nlohmann::json{{"band_N", m.band_N}, {"friction_cone_N", m.cone_N}};
  };
  return {{"internal_force_N", range(g.internal_N)},
          {"normal_force_N", {range(g.normal_N[0]), range(g.normal_N[1])}},
          {"penetration_m", {range(g.penetration_m[0]), range(g.penetration_m[1])}},
          {"margins", margins(g.margins)},
          {"constant_force_margins", margins(g.constant_margins)},
          {"blend", g.blend},
          {"time_s", time_s}};
}

}  // namespace cograsp::planner
