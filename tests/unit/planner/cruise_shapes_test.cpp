// The cruise start and stop (segment.hpp, jerk_phases.hpp) against their closed forms: the phases'
// durations and distances from the path jerk j and acceleration a, z, z', z'' and the path jerk
// inside each phase, continuity across them, time and distance as inverses; and the refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner_host/planner/segment.hpp"

namespace cograsp::planner {
namespace {

constexpr double J = 100, A = 10;

TEST(CruiseShapes, AStartRampsHoldsEasesOffAndCruises) {
  Segment s;
  ASSERT_TRUE(Segment::cruise_start(4.0, 1.0, J, A, s));  // cruise at ṡ = 2
  // Ramp t1 = A / J = 0.1 s, hold t2 = 2 / A - t1 = 0.1 s, ease-off 0.1 s; the opening covers
  // 2 (2 t1 + t2) / 2 = 0.3, the cruise the other 0.7 at ṡ = 2: 0.35 s.
  EXPECT_TRUE(s.cruising());
  EXPECT_NEAR(s.duration(), 0.65, 1e-12);
  EXPECT_NEAR(s.junction(), 0.3, 1e-12);  // where the cruise begins
  const ZState end = s.end();
  EXPECT_NEAR(end.z, 4.0, 1e-12);
  EXPECT_NEAR(end.dz, 0.0, 1e-12);
  EXPECT_EQ(end.ddz, 0.0);
  // In the ramp at t = 0.05: s = J t³/6, ṡ = J t²/2, s̈ = J t.
  const double t = 0.05, sigma = J * t * t * t / 6, v = 0.5 * J * t * t;
  const ZState r = s.at(sigma);
  EXPECT_NEAR(r.z, v * v, 1e-12);
  EXPECT_NEAR(r.dz, 2 * J * t, 1e-9);
  EXPECT_NEAR(r.ddz, 2 * J / v, 1e-6);
  EXPECT_NEAR(s.time_to(sigma), t, 1e-12);
  EXPECT_NEAR(s.sigma_at_time(t), sigma, 1e-14);
  EXPECT_EQ(s.path_jerk(sigma), J);
  // The hold (s̈ = A), the ease-off (s⃛ = -J), the cruise.
  EXPECT_NEAR(s.at(s.sigma_at_time(0.15)).dz, 2 * A, 1e-9);
  EXPECT_EQ(s.path_jerk(s.sigma_at_time(0.15)), 0.0);
  EXPECT_EQ(s.path_jerk(s.sigma_at_time(0.25)), -J);
  EXPECT_EQ(s.path_jerk(0.5), 0.0);
  EXPECT_NEAR(s.at(0.5).z, 4.0, 1e-12);
  // z and z' continue across every jump of the path jerk; time and distance are inverses.
  std::array<double, 5> jumps{};
  ASSERT_EQ(s.jumps(jumps), 3);
  for (int i = 0; i < 3; ++i) {
    const ZState a = s.at(jumps[i] * (1 - 1e-9)), b = s.at(jumps[i] * (1 + 1e-9));
    EXPECT_NEAR(a.z, b.z, 1e-7);
    EXPECT_NEAR(a.dz, b.dz, 1e-6);
  }
  for (double x = 0.01; x < 1; x += 0.07) EXPECT_NEAR(s.sigma_at_time(s.time_to(x)), x, 1e-12);
}

TEST(CruiseShapes, ASmallSpeedIsReachedWithoutTheHold) {
  Segment s;
  ASSERT_TRUE(Segment::cruise_start(0.25, 1.0, J, A, s));  // ṡ = 0.5 < A² / J = 1: a triangle
  const double t1 = std::sqrt(0.5 / J);
  EXPECT_NEAR(s.duration(), 2 * t1 + (1 - 0.5 * t1) / 0.5, 1e-12);
  EXPECT_NEAR(s.at(s.sigma_at_time(t1)).dz, 2 * J * t1, 1e-9);  // the peak acceleration J t1 < A
}

TEST(CruiseShapes, AStartThatCannotReachItsCruiseIsRefused) {
  Segment s;
  EXPECT_FALSE(Segment::cruise_start(4.0, 0.25, J, A, s));  // the opening needs 0.3
  EXPECT_FALSE(Segment::cruise_start(4.0, 1.0, 0.0, A, s));
  EXPECT_FALSE(Segment::cruise_start(0.0, 1.0, J, A, s));
}

TEST(CruiseShapes, AStopEasesOffCruisesAndBrakesToRest) {
  const ZState entry{4.0, 4.0, 0.0};  // ṡ = 2, s̈ = 2
  Segment s;
  ASSERT_TRUE(Segment::cruise_stop(entry, 1.0, J, A, s));
  // Ease-off at -J for 0.02 s to ṡ = 2.02 over 0.02 (2 + 0.02 (1 - 100 0.02 / 6)); braking ramps of
  // 0.1 s and a hold of 2.02 / A - 0.1 s over 2.02 (0.2 + 0.102) / 2; the cruise between.
  const double tau0 = 0.02, v = 2.02, ease = tau0 * (2 + tau0 * (1 - J * tau0 / 6));
  const double t2 = v / A - 0.1, braking = 0.5 * v * (0.2 + t2), cruise = 1 - ease - braking;
  EXPECT_NEAR(s.duration(), tau0 + cruise / v + 0.2 + t2, 1e-12);
  EXPECT_NEAR(s.junction(), ease + cruise, 1e-12);  // where the braking begins
  EXPECT_EQ(s.shape(), Segment::Shape::stop);
  const ZState e = s.at(0);
  EXPECT_NEAR(e.z, entry.z, 1e-12);
  EXPECT_NEAR(e.dz, entry.dz, 1e-12);
  EXPECT_NEAR(e.ddz, -2 * J / 2, 1e-9);  // the path jerk jumps to -J at the entry
  EXPECT_EQ(s.path_jerk(0.5 * ease), -J);
  EXPECT_EQ(s.path_jerk(ease + 0.5 * cruise), 0.0);
  EXPECT_NEAR(s.at(ease + 0.5 * cruise).z, v * v, 1e-9);
  EXPECT_EQ(s.path_jerk(1.0), J);  // the last ramp to rest
  EXPECT_EQ(s.at(1.0).z, 0.0);
  EXPECT_NEAR(s.sigma_at_time(s.duration()), 1.0, 1e-12);
  // Made again from its entry, it is the same stop.
  Segment again;
  ASSERT_TRUE(s.stop_from(entry, again));
  EXPECT_EQ(again.duration(), s.duration());
  // A decelerating entry eases off with +J.
  ASSERT_TRUE(Segment::cruise_stop({4.0, -4.0, 0.0}, 1.0, J, A, s));
  EXPECT_EQ(s.path_jerk(0.001), J);
}

TEST(CruiseShapes, AStopThatCannotBrakeInItsLengthIsRefused) {
  Segment s;
  EXPECT_FALSE(Segment::cruise_stop({4.0, 0.0, 0.0}, 0.25, J, A, s));  // braking alone takes 0.3
  EXPECT_FALSE(Segment::cruise_stop({0.0, 0.0, 0.0}, 1.0, J, A, s));
  EXPECT_FALSE(Segment::cruise_stop({4.0, -400.0, 0.0}, 1.0, J, A, s));  // stops while easing off
}

}  // namespace
}  // namespace cograsp::planner
