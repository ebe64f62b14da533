// The tool motion a table stores, recomputed independently: the Taylor-series forward kinematics
// (RobotKinematics::tool_motion) against central differences of the plain forward kinematics along
// a smooth joint motion of the paper's robot.
// Tolerances: the same forward kinematics (1e-12, rounding); against central differences 1e-6,
// which bounds their truncation error O(h²) at the step used.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/math/so3.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/robot_kinematics.hpp"

namespace cograsp::tables {
namespace {

using task::Vec6d;

// q(t) = q0 + a sin(w t + p), per joint, and its derivatives.
struct Motion {
  Vec6d q0{0.1, 0.5, -1.0, 0.2, 0.8, -0.3}, a{0.3, 0.2, 0.25, 0.5, 0.4, 0.6}, w{3, 4, 5, 6, 7, 8}, p{0, 1, 2, 3, 4, 5};
  Vec6d d(double t, int k) const {
    Vec6d r{};
    for (int j = 0; j < 6; ++j) {
      const double ph = w[j] * t + p[j] + k * M_PI / 2;  // d^k/dt^k sin = w^k sin(. + k π/2)
      r[j] = (k == 0 ? q0[j] : 0.0) + a[j] * std::pow(w[j], k) * std::sin(ph);
    }
    return r;
  }
};

TEST(ToolMotion, MatchesDifferencesOfTheForwardKinematics) {
  const scenario::Scenario sc = scenario::load_scenario(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml");
  const task::RobotKinematics robot(sc.robots[0]);
  const Motion m;
  const double e = 1e-5;  // central differences: truncation ~ e² f''' / 6, rounding ~ 1e-16 / e
  const auto& B = sc.robots[0].base_in_world;
  // The tool in the base frame by the plain forward kinematics.
  auto pose = [&](double t) {
    scenario::Pose w = robot.tool_in_world(m.d(t, 0));
    return scenario::Pose{num::mul<double>(num::transpose(B.rotation), w.rotation),
                          num::transpose_times(B.rotation, w.origin - B.origin)};
  };
  auto motion = [&](double t) { return robot.tool_motion(m.d(t, 0), m.d(t, 1), m.d(t, 2), m.d(t, 3)); };
  for (double t : {0.0, 0.37, 1.1}) {
    const task::ToolMotion x = motion(t), xp = motion(t + e), xm = motion(t - e);
    const scenario::Pose P = pose(t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(x.position[0][i], P.origin[i], 1e-12);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(x.rotation[0].m[i][j], P.rotation.m[i][j], 1e-12);
      for (int k = 1; k <= 3; ++k) {
        const double fd = (xp.position[k - 1][i] - xm.position[k - 1][i]) / (2 * e);
        EXPECT_NEAR(x.position[k][i], fd, 1e-6 * (1 + std::abs(fd))) << "order " << k << " at t = " << t;
      }
      for (int k = 1; k <= 2; ++k) {
        const double fd = (xp.angular_velocity[k - 1][i] - xm.angular_velocity[k - 1][i]) / (2 * e);
        EXPECT_NEAR(x.angular_velocity[k][i], fd, 1e-6 * (1 + std::abs(fd))) << "ω order " << k;
      }
      for (int j = 0; j < 3; ++j) {
        const double fd = (xp.rotation[0].m[i][j] - xm.rotation[0].m[i][j]) / (2 * e);
        EXPECT_NEAR(x.rotation[1].m[i][j], fd, 1e-6);
      }
    }
    // ω from the rotation alone: log(R(t+e) R(t-e)ᵀ) / 2e.
    const auto w = math::log_so3(num::mul<double>(pose(t + e).rotation, num::transpose(pose(t - e).rotation)));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x.angular_velocity[0][i], w[i] / (2 * e), 1e-6);
  }
}

}  // namespace
}  // namespace cograsp::tables
