// Physical inertia: principal moments in closed form against a rotated diagonal tensor, and each
// verdict of why_not_physical on both sides.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/robot/rigid_body.hpp"

namespace cograsp::robot {
namespace {

using Mat3 = num::Mat3<double>;

// R diag(d) Rᵀ for a rotation about a skew axis.
Mat3 rotated(double a, double b, double c) {
  const double t = 0.7, u = std::cos(t), v = std::sin(t);
  const Mat3 Rz{{{u, -v, 0}, {v, u, 0}, {0, 0, 1}}}, Rx{{{1, 0, 0}, {0, u, -v}, {0, v, u}}};
  const Mat3 R = num::mul<double>(Rz, Rx);
  const Mat3 D{{{a, 0, 0}, {0, b, 0}, {0, 0, c}}};
  return num::mul<double>(num::mul<double>(R, D), num::transpose(R));
}

TEST(RigidBody, PrincipalMomentsOfARotatedTensor) {
  const auto e = principal_moments(rotated(0.3, 0.1, 0.35));
  EXPECT_NEAR(e[0], 0.1, 1e-14);
  EXPECT_NEAR(e[1], 0.3, 1e-14);
  EXPECT_NEAR(e[2], 0.35, 1e-14);
}

TEST(RigidBody, PhysicalAndNotPhysical) {
  EXPECT_EQ(why_not_physical(rotated(0.3, 0.1, 0.35)), "");
  EXPECT_EQ(why_not_physical(rotated(0, 0, 0)), "");        // a point mass
  EXPECT_EQ(why_not_physical(rotated(0.1, 0.1, 0.2)), "");  // a thin disc: equality holds
  EXPECT_NE(why_not_physical(rotated(0.1, -0.01, 0.1)).find("negative"), std::string::npos);
  EXPECT_NE(why_not_physical(rotated(0.1, 0.1, 0.3)).find("triangle"), std::string::npos);
  Mat3 skew = rotated(0.3, 0.1, 0.35);
  skew.m[0][1] += 0.01;
  EXPECT_NE(why_not_physical(skew).find("symmetric"), std::string::npos);
  Mat3 nan = rotated(0.3, 0.1, 0.35);
  nan.m[2][2] = std::nan("");
  EXPECT_NE(why_not_physical(nan).find("finite"), std::string::npos);
}

}  // namespace
}  // namespace cograsp::robot
