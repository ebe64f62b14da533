// The Puma 560 reference values published with the consensus parameter set (examples/robots/SOURCES.md).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/chain_eval.hpp"

namespace cograsp::test {
namespace {

const Vec6 kQn{0, M_PI / 4, M_PI, 0, M_PI / 4, 0};

TEST(Puma560Reference, GravityTorque) {
  const Chain6 c = robot::make_chain<6>(puma560(), robot::DriveModel::rigid_bodies);
  const Vec6 g = rnea(c, kQn, Vec6{}, Vec6{});
  const double expected[6] = {0, 31.6399, 6.0351, 0, 0.0283, 0};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(g[j], expected[j], 5e-5) << "joint " << j + 1;
}

TEST(Puma560Reference, FlangePosition) {
  const Chain6 c = robot::make_chain<6>(puma560(), robot::DriveModel::rigid_bodies);
  const auto k = fk(c, kQn);
  // The reference is rounded to 4 decimals; y is -d3 = -0.15005 exactly, on the rounding boundary,
  // and the URDF's 8-digit pi/2 moves it by 1.4e-9: half a unit of the last digit plus that.
  const double tol = 5e-5 + 1e-8;
  EXPECT_NEAR(k.tool.origin.x, 0.5963, tol);
  EXPECT_NEAR(k.tool.origin.y, -0.1501, tol);
  EXPECT_NEAR(k.tool.origin.z, -0.0144, tol);
}

TEST(Puma560Reference, MassMatrixDiagonalWithoutRotorInertia) {
  const Mat6 M = mass(robot::make_chain<6>(puma560(), robot::DriveModel::rigid_bodies), kQn);
  const double expected[6] = {2.8753, 2.0889, 0.3610, 0.0017, 0.0006, 0.0};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(M[j][j], expected[j], 5e-5) << "joint " << j + 1;
}

TEST(Puma560Reference, MassMatrixDiagonalWithRotorInertia) {
  const Mat6 M = mass(robot::make_chain<6>(puma560(), robot::DriveModel::with_drives), kQn);
  const double expected[6] = {3.6594, 4.4137, 0.9378, 0.1925, 0.1713, 0.1941};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(M[j][j], expected[j], 5e-5) << "joint " << j + 1;
}

}  // namespace
}  // namespace cograsp::test
