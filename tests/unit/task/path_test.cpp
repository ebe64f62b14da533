// The object path: a C⁴ quintic spline through the waypoints; ω_S and its derivatives against
// finite differences of R_IS(s).
// Tolerances: at the knots and for vanishing derivatives the spline is exact (1e-12, 1e-9:
// rounding); continuity across knots and the finite differences are bounded by the differences'
// truncation error, growing with the derivative's order (1e-8 ... 1e-4).
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/path/object_path.hpp"

namespace cograsp::path {
namespace {

scenario::PathSpec sample_path() {
  scenario::PathSpec p;
  p.waypoints = {{{0.0, 0.0, 0.5}, math::rotation_from_rpy(0, 0, 0)},
                 {{0.1, 0.2, 0.6}, math::rotation_from_rpy(0.2, -0.1, 0.4)},
                 {{0.0, 0.3, 0.7}, math::rotation_from_rpy(0.3, 0.2, 0.9)},
                 {{-0.1, 0.35, 0.55}, math::rotation_from_rpy(0.1, 0.3, 1.2)}};
  return p;
}

TEST(QuinticSpline, InterpolatesAndIsFourTimesContinuouslyDifferentiable) {
  const std::vector<double> knots{0.0, 0.2, 0.5, 0.8, 1.0};
  const std::vector<num::Vec3<double>> values{{0, 0, 0}, {1, 2, 0}, {0, 1, 3}, {2, 0, 1}, {1, 1, 1}};
  const QuinticSpline sp(knots, values);
  for (std::size_t k = 0; k < knots.size(); ++k) {
    const auto e = sp.expand<5>(knots[k]);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(e[d].value(), values[k][d], 1e-12);
  }
  // Derivatives 1..4 agree from the left and the right of every interior knot.
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    const auto left = sp.expand<5>(knots[k] - 1e-12), right = sp.expand<5>(knots[k]);
    for (int d = 0; d < 3; ++d)
      for (int r = 1; r <= 4; ++r)
        EXPECT_NEAR(left[d].derivative(r), right[d].derivative(r), 1e-6 * (1 + std::abs(right[d].derivative(r))))
            << "knot " << k << " derivative " << r;
  }
  // Straight ends: second and third derivatives vanish at s = 0 and 1.
  for (double s : {0.0, 1.0})
    for (int d = 0; d < 3; ++d)
      for (int r = 2; r <= 3; ++r) EXPECT_NEAR(sp.expand<5>(s)[d].derivative(r), 0.0, 1e-9);
}

TEST(ObjectPath, PassesThroughWaypointsAndItsAngularVelocityMatchesFiniteDifferences) {
  const scenario::PathSpec spec = sample_path();
  const ObjectPath path(spec, "test.yaml");
  for (std::size_t k = 0; k < spec.waypoints.size(); ++k) {
    const auto kin = path.kinematics(path.knots()[k]);
    EXPECT_LT(num::dot(kin.r - spec.waypoints[k].position_m, kin.r - spec.waypoints[k].position_m), 1e-24);
    EXPECT_LT(math::rotation_angle_between(kin.R, spec.waypoints[k].rotation), 1e-12);
  }
  const double h = 1e-5;
  for (double s = 0.02; s < 0.99; s += 0.0731) {
    const auto k0 = path.kinematics(s), kp = path.kinematics(s + h), km = path.kinematics(s - h);
    // ω: R' Rᵀ = [ω]x; ω' and ω'' as central differences of ω and ω'.
    const math::Vec3 w_fd = num::scale(1.0 / (2 * h), math::log_so3(num::mul<double>(kp.R, num::transpose(km.R))));
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(k0.omega[a], w_fd[a], 1e-7);
      EXPECT_NEAR(k0.domega[a], (kp.omega[a] - km.omega[a]) / (2 * h), 1e-5);
      EXPECT_NEAR(k0.ddomega[a], (kp.domega[a] - km.domega[a]) / (2 * h), 1e-4);
      EXPECT_NEAR(k0.dr[a], (kp.r[a] - km.r[a]) / (2 * h), 1e-8);
      EXPECT_NEAR(k0.ddr[a], (kp.dr[a] - km.dr[a]) / (2 * h), 1e-6);
      EXPECT_NEAR(k0.dddr[a], (kp.ddr[a] - km.ddr[a]) / (2 * h), 1e-4);
    }
  }
}

}  // namespace
}  // namespace cograsp::path
