#include "tables/compiler/plan_signals.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/model/rnea.hpp"
#include "firmware/num/fixed_host.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/io/files.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan_grasp_force.hpp"
#include "planner_host/robot/fixed_chain.hpp"
#include "planner_host/task/task_inertia.hpp"
#include "tables/format/model_hash.hpp"

namespace cograsp::tables {
namespace {

std::string column_name(int robot, const char* what, int joint) {
  std::string n = "r";
  n.append(std::to_string(robot + 1)).append("_").append(what);
  if (joint > 0) n.append(std::to_string(joint));
  return n;
}

// Order `order` + 1 of a signal as the rate of its order `order`: central differences, one-sided at
// the first and last sample.
void rate_by_differences(std::vector<std::vector<RobotSample>>& out, int r, int signal, int order, double period_s) {
  const std::size_t n = out.size();
  if (n < 2) return;
  for (int c = 0; c < kSignalSpecs[static_cast<std::size_t>(signal)].components; ++c)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i > 0 ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
      out[i][r][signal][order + 1][c] =
          (out[b][r][signal][order][c] - out[a][r][signal][order][c]) / (static_cast<double>(b - a) * period_s);
    }
}

// The gears' deflection τ_s/K and its rate at every sample. The gear carries the link side of the
// plan's joint torque: the csv's τ less the rotor's inertia and the drive's friction (both act on the
// motor side of the gear, as in the plant). The rate by central differences, and zero at the first
// and last sample: the controller holds those while pressing and holding, at rest.
void gear_deflection(const planner::Trajectory& csv, int r, const task::RobotKinematics& robot,
                     const scenario::RobotSetup& setup, double period_s, std::vector<std::vector<RobotSample>>& out) {
  const std::size_t n = csv.samples();
  for (int j = 0; j < 6; ++j) {
    const double K = setup.robot.joints[static_cast<std::size_t>(j)].drive.gear_stiffness_N_m_per_rad;
    const auto& drive = robot.chain().drives[j];
    const int tau = csv.column_index(column_name(r, "tau", j + 1)), qd = csv.column_index(column_name(r, "qd", j + 1)),
              qdd = csv.column_index(column_name(r, "qdd", j + 1));
    for (std::size_t i = 0; i < n; ++i) {
      const double link = csv.rows[i][tau] - drive.rotor_inertia * csv.rows[i][qdd] -
                          model::drive_friction<model::DoubleQuantities>(drive, csv.rows[i][qd]);
      out[i][r][8][0][j] = K > 0 ? link / K : 0.0;
    }
  }
  rate_by_differences(out, r, 8, 0, period_s);
  for (int j = 0; j < 6 && n > 0; ++j) out[0][r][8][1][j] = out[n - 1][r][8][1][j] = 0.0;
}

}  // namespace

void PlanSignals::extend_at_rest(std::size_t count) {
  if (samples.empty()) return;
  std::vector<RobotSample> rest = samples.back();
  for (RobotSample& r : rest)
    for (int s = 0; s < kSignalsPerRobot; ++s)
      for (int o = 0; o < kMaxOrders; ++o)
        for (double& v : r[s][o])
          if (o > 0 || kSignalSpecs[s].kind == SignalKind::tool_angular_velocity) v = 0;  // rates
  while (samples.size() < count) samples.push_back(rest);
}

PlanSignals plan_signals(const planner::PlanDirectory& plan, const planner::PlanScenario& scenario) {
  const planner::Trajectory& csv = plan.trajectory;
  PlanSignals out;
  out.robots = scenario.robots();
  out.contact = scenario.grasp() != nullptr;
  out.period_us = static_cast<std::uint32_t>(std::lround(plan.period_s * 1e6));
  if (std::abs(out.period_us * 1e-6 - plan.period_s) > 1e-12 || out.period_us == 0)
    throw io::input_error(plan.dir + "/plan.json", 0, "period_s", "must be a whole number of microseconds");
  const std::size_t n = csv.samples();
  out.plan_samples = n;
  out.samples.assign(n, std::vector<RobotSample>(static_cast<std::size_t>(out.robots)));
  // The grasp-force profile: f_N* and the penetration that makes it (plan_grasp_force.hpp).
  task::GraspForceProfile force;
  if (out.contact)
    force = planner::plan_grasp_force(*scenario.task_model(), scenario.grasp()->admittance, plan.period_s,
                                      [&](const std::string& name) { return csv.column(name); });
  static const char* const kJointColumns[4] = {"q", "qd", "qdd", "qddd"};
  for (int r = 0; r < out.robots; ++r) {
    std::array<std::array<int, 6>, 4> col{};
    for (int o = 0; o < 4; ++o)
      for (int j = 0; j < 6; ++j) col[o][j] = csv.column_index(column_name(r, kJointColumns[o], j + 1));
    const task::RobotKinematics& robot = scenario.robot(r);
    for (std::size_t i = 0; i < n; ++i) {
      RobotSample& x = out.samples[i][r];
      task::Vec6d q[4];
      for (int o = 0; o < 4; ++o)
        for (int j = 0; j < 6; ++j) q[o][j] = x[0][o][j] = csv.rows[i][col[o][j]];
      const task::ToolMotion m = robot.tool_motion(q[0], q[1], q[2], q[3]);
      for (int o = 0; o < 4; ++o)
        for (int c = 0; c < 3; ++c) x[1][o][c] = m.position[o][c];
      for (int o = 0; o < 2; ++o)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) x[2][o][3 * a + b] = m.rotation[o].m[a][b];
      for (int o = 0; o < 3; ++o)
        for (int c = 0; c < 3; ++c) x[3][o][c] = m.angular_velocity[o][c];
      if (out.contact) {
        x[4][0][0] = force.normal_N[r][i];
        x[7][0][0] = force.penetration_m[r][i] - scenario.grasp()->contact.penetration_m;
        const std::array<double, 6> sigma = task::inverse_root_task_inertia(robot.chain(), q[0]);
        for (int c = 0; c < 3; ++c) x[5][0][c] = sigma[c], x[6][0][c] = sigma[c + 3];
      }
    }
    if (!out.contact) continue;
    gear_deflection(csv, r, robot, scenario.setup(r), plan.period_s, out.samples);
    for (int signal : {5, 6, 7}) rate_by_differences(out.samples, r, signal, 0, plan.period_s);  // σ̇, Δẋ
    rate_by_differences(out.samples, r, 8, 1, plan.period_s);                                    // δ̈
  }
  return out;
}

std::uint64_t file_hash(const std::string& file) {
  const std::vector<std::uint8_t> bytes = io::read_bytes(file);
  Fnv1a64 h;
  h.add_bytes(bytes.data(), bytes.size());
  return h.value();
}

}  // namespace cograsp::tables
