// The admittance law produces the admittance it promises: with an ideal position loop (the robot is
// where q_c says), a step wrench along one contact-frame axis moves Δz along that axis as the
// second-order system (6) with m_i = k_M,i / σ_i² (38), d_i = 2 ξ_i sqrt(k_i m_i) and k_i computed from
// the scenario and the task inertia, not read back from the controller, and leaves the other axes
// alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "firmware/control/admittance.hpp"
#include "firmware/num/scalar_double.hpp"
#include "planner_host/control/controller_setup.hpp"
#include "planner_host/task/task_inertia.hpp"
#include "tables/compiler/plan_signals.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::control {
namespace {

using P = DoubleControl;
using Q = P::Model;

// x(t) of m x'' + d x' + k x = H from rest, overdamped (ξ > 1).
double step_response(double H, double m, double d, double k, double t) {
  const double w = std::sqrt(k / m), xi = d / (2 * std::sqrt(k * m)), s = std::sqrt(xi * xi - 1);
  const double l1 = w * (-xi + s), l2 = w * (-xi - s);
  return H / k * (1 + (l2 * std::exp(l1 * t) - l1 * std::exp(l2 * t)) / (l1 - l2));
}

// The paper scenario with its admittance's k_M replaced (robot files by absolute path).
std::string with_mass_factors(const std::string& k_M) {
  std::ifstream in(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string y = text.str();
  for (std::size_t p; (p = y.find(" robots/")) != std::string::npos;)
    y.replace(p, 8, " " COGRASP_SOURCE_DIR "/examples/robots/");
  y.replace(y.find("  k_M: 1"), 8, "  k_M: " + k_M);
  const std::string path = test::scratch_path("cograsp_admittance_k_M.yaml").string();
  std::ofstream(path) << y;
  return path;
}

void expect_second_order_step_responses(const std::string& scenario_file) {
  const planner::PlanScenario scenario(scenario_file);
  const ControllerConfig<P> config = control_setup::double_config(scenario);
  const RobotConfig<P>& c = config.robots[0];
  const task::Vec6d q0 = scenario.robot(0).initial_q();
  model::ChainKinematics<Q, 6> k0{};
  model::forward_kinematics(c.chain, q0, k0);
  tables::RobotReferenceT<Q> ref{};
  ref.position = k0.tool.origin;
  ref.rotation = k0.tool.rotation;
  const std::array<double, 6> sigma = task::inverse_root_task_inertia(scenario.robot(0).chain(), q0);
  for (int i = 0; i < 3; ++i) ref.inverse_root_mass[i] = sigma[i], ref.inverse_root_inertia[i] = sigma[i + 3];

  const double dt = config.period;
  const auto& adm = scenario.grasp()->admittance;
  for (int axis = 0; axis < 6; ++axis) {
    // From the scenario and the task inertia alone (38): m = k_M Λ_ii = k_M / σ², d = 2 ξ √(k m).
    const double k = adm.K_E[axis], m = adm.k_M[axis] / (sigma[axis] * sigma[axis]);
    const double d = 2 * adm.xi[axis] * std::sqrt(k * m);
    AdmittanceState<P> s{};
    s.q_c = q0;
    model::ToolWrench<Q> h{};
    const double H = axis < 3 ? 10.0 : 0.5;  // N, N m
    (axis < 3 ? h.force[axis] : h.moment[axis - 3]) = H;
    AdmittanceResult<P> a{};
    double worst = 0, worst_discrete = 0, worst_other = 0;
    double x = 0, v = 0;  // the same semi-implicit Euler on the scalar equation
    int steps = 1;
    for (int n = 0; n <= steps; ++n) {
      admittance_step(c, ref, s, h, Q::Length{}, a);
      if (n == 0) {
        // The controller's own 1/m and d/m agree with them.
        const double inverse_m = axis < 3 ? a.inverse_mass_linear[axis] : a.inverse_mass_angular[axis - 3];
        const double d_over_m = axis < 3 ? a.damping_rate_linear[axis] : a.damping_rate_angular[axis - 3];
        EXPECT_NEAR(inverse_m * m, 1, 1e-12) << "axis " << axis;
        EXPECT_NEAR(d_over_m * m / d, 1, 1e-12) << "axis " << axis;
        const double xi = d / (2 * std::sqrt(k * m)), slow = std::sqrt(k / m) * (xi - std::sqrt(xi * xi - 1));
        steps = static_cast<int>(12 / slow / dt);  // until the slow pole has decayed to e^-12
      }
      const double z[6] = {a.position_error[0], a.position_error[1], a.position_error[2],
                           a.rotation_error[0], a.rotation_error[1], a.rotation_error[2]};
      worst = std::max(worst, std::abs(z[axis] - step_response(H, m, d, k, n * dt)));
      worst_discrete = std::max(worst_discrete, std::abs(z[axis] - x));
      v += dt * (H - d * v - k * x) / m;
      x += dt * v;
      for (int o = 0; o < 6; ++o)
        if (o != axis) worst_other = std::max(worst_other, std::abs(z[o]));
      integrate(s, a.ddq_c, dt);
    }
    const double settled = axis < 3 ? a.position_error[axis] : a.rotation_error[axis - 3];
    std::printf(
        "axis %d: m = %.4g, d = %.4g, k = %.4g: |Δz - scalar Euler| <= %.2e, |Δz - continuous| <= %.2e, settled "
        "%.2e off, other axes %.2e (of the step)\n",
        axis + 1, m, d, k, worst_discrete / (H / k), worst / (H / k), std::abs(settled / (H / k) - 1),
        worst_other / (H / k));
    // Against the scalar recurrence: what is left is M_E changing as the pose moves and the
    // frames turning (measured up to 1.1e-6 of the step). Against the continuous response: plus
    // the discretisation, largest on the stiff wrist axes (fast pole times 400 µs up to 0.8;
    // measured up to 1.2e-2).
    EXPECT_LT(worst_discrete, 1e-4 * H / k) << "axis " << axis << ", m = " << m << ", d = " << d;
    EXPECT_LT(worst, 0.02 * H / k) << "axis " << axis << ", m = " << m << ", d = " << d;
    // Settled but for e^-12 of the slow pole (6.1e-6; measured 6.3e-6 to 6.8e-6).
    EXPECT_NEAR(settled, H / k, 2e-5 * H / k) << "axis " << axis;
    EXPECT_LT(worst_other, 1e-5 * H / k) << "axis " << axis << ": the other axes moved";  // measured <= 1.6e-6
  }
}

TEST(Admittance, StepWrenchGivesTheSecondOrderResponseOfEquation6) {
  expect_second_order_step_responses(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
}

// k_M per contact-frame axis: each axis's mass is its own factor times Λ_ii (a controller that took
// one factor for all would miss m on five of the six axes).
TEST(Admittance, EachAxisTakesItsOwnMassFactor) {
  expect_second_order_step_responses(with_mass_factors("[0.6, 1.5, 1, 0.8, 1, 1.2]"));
}

}  // namespace
}  // namespace cograsp::control
