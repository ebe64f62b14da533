// Forward kinematics, the geometric Jacobian and J̇q̇ of the generic model (double instantiation),
// held against finite differences and closed-form poses.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/chain_eval.hpp"

namespace cograsp::test {
namespace {

class Kinematics : public ::testing::TestWithParam<const char*> {
 protected:
  robot::RobotDescription robot() const { return std::string(GetParam()) == "racer3" ? racer3() : puma560(); }
};

TEST(KinematicsClosedForm, Racer3StretchedUpwardAtZero) {
  // At q = 0 the Racer 3 points straight up: d1 + a2 + d4 + d6 = 0.365 + 0.270 + 0.306 + 0.080 m (the
  // link offsets a1 and a3 cancel); the URDF's rounded 1.5708 rad rotations leave a few µm sideways.
  const Chain6 c = robot::make_chain<6>(racer3(), robot::DriveModel::rigid_bodies);
  const auto k = fk(c, Vec6{});
  EXPECT_NEAR(k.tool.origin.z, 0.365 + 0.270 + 0.306 + 0.080, 1e-5);
  EXPECT_NEAR(k.tool.origin.x, 0.0, 1e-5);
  EXPECT_NEAR(k.tool.origin.y, 0.0, 1e-5);
}

TEST(KinematicsClosedForm, PumaFlangeFollowsDhChain) {
  // Puma 560 at q = 0 in standard DH: the flange sits at (a2 + ..., ...) from the DH table, computed
  // here by multiplying the DH transforms by hand.
  const double d[6] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double a[6] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, -M_PI / 2, M_PI / 2, -M_PI / 2, 0};
  std::mt19937 rng(7);
  const robot::RobotDescription r = puma560();
  const Chain6 c = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec6 q = random_configuration(rng, r);
    double T[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (int i = 0; i < 6; ++i) {
      const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
      const double A[4][4] = {
          {ct, -st * ca, st * sa, a[i] * ct}, {st, ct * ca, -ct * sa, a[i] * st}, {0, sa, ca, d[i]}, {0, 0, 0, 1}};
      double P[4][4] = {};
      for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
          for (int z = 0; z < 4; ++z) P[x][y] += T[x][z] * A[z][y];
      std::copy(&P[0][0], &P[0][0] + 16, &T[0][0]);
    }
    const auto k = fk(c, q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(k.tool.origin[i], T[i][3], 1e-7) << "trial " << trial;
  }
}

TEST_P(Kinematics, FramesAreRotations) {
  std::mt19937 rng(1);
  const robot::RobotDescription r = robot();
  const Chain6 c = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
  for (int trial = 0; trial < 100; ++trial) {
    const auto k = fk(c, random_configuration(rng, r));
    const auto RtR = num::transpose_mul<double>(k.tool.rotation, k.tool.rotation);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(RtR.m[i][j], i == j ? 1.0 : 0.0, 1e-12);
  }
}

TEST_P(Kinematics, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  std::mt19937 rng(2);
  const robot::RobotDescription r = robot();
  const Chain6 c = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec6 q = random_configuration(rng, r);
    const auto J = jac(c, q);
    const auto k0 = fk(c, q);
    for (int j = 0; j < 6; ++j) {
      Vec6 qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const auto kp = fk(c, qp), km = fk(c, qm);
      // ω from Ṙ Rᵀ = [ω]x.
      num::Mat3<double> dR{};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) dR.m[a][b] = (kp.tool.rotation.m[a][b] - km.tool.rotation.m[a][b]) / (2 * h);
      const auto W = num::mul<double>(dR, num::transpose(k0.tool.rotation));
      const V3 w{W.m[2][1], W.m[0][2], W.m[1][0]};
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(J.linear[j][a], (kp.tool.origin[a] - km.tool.origin[a]) / (2 * h), 1e-8);
        EXPECT_NEAR(J.angular[j][a], w[a], 1e-8);
      }
    }
  }
}

TEST_P(Kinematics, JdotQdotMatchesFiniteDifferencesOfJQdot) {
  std::mt19937 rng(3);
  const robot::RobotDescription r = robot();
  const Chain6 c = robot::make_chain<6>(r, robot::DriveModel::rigid_bodies);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec6 q = random_configuration(rng, r);
    const Vec6 qd = random_vector(rng, 5.0);
    const auto drift = model::jdot_qdot(c, fk(c, q), qd);
    // d/dt (J(q) q̇) at q̈ = 0 is the derivative along q̇.
    const Vec6 vp = twist(jac(c, add_scaled(q, h, qd)), qd);
    const Vec6 vm = twist(jac(c, add_scaled(q, -h, qd)), qd);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(drift.linear[a], (vp[a] - vm[a]) / (2 * h), 1e-6 * (1 + std::abs(drift.linear[a])));
      EXPECT_NEAR(drift.angular[a], (vp[a + 3] - vm[a + 3]) / (2 * h), 1e-6 * (1 + std::abs(drift.angular[a])));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, Kinematics, ::testing::Values("racer3", "puma560"),
                         [](const auto& p) { return std::string(p.param); });

}  // namespace
}  // namespace cograsp::test
