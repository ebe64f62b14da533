// DP3's safety ranking against closed forms: the jerk-limited stopping distance in its three regimes,
// and the verdict on a straight line with one joint (q' = 1, so the path's limits are the joint's),
// where rest is reachable from (s, ṡ) exactly when the stopping distance fits into 1 - s. Each
// verdict is shown on both sides of its boundary.
#include <gtest/gtest.h>

#include <cmath>

#include "planner_host/planner/reachability.hpp"
#include "planner_host/planner/safety_ranking.hpp"

namespace cograsp::planner {
namespace {

constexpr double kV = 2, kA = 10, kJ = 400;  // rad/s, rad/s², rad/s³

// One joint moving by 1 rad along s, no torque limit: the path's limits are the joint's.
Problem line(int N_s = 1001, int N_ch = 1) {
  Problem p;
  p.n_joints = 1;
  p.limits.push_back({"r", "j1", kV, kA, kJ, TorqueCurve()});
  p.N_s = N_s, p.N_ch = N_ch;
  const int n = (N_s - 1) * N_ch + 1;
  for (int i = 0; i < n; ++i) {
    Sample x;
    x.s = static_cast<double>(i) / (n - 1);
    x.joints[0].dq = 1;
    p.samples.push_back(x);
  }
  return p;
}

// A symmetric S-curve stop from v without an acceleration limit: v = J t², distance v t.
TEST(StoppingDistance, WithoutReachingTheDecelerationLimitIsTwoJerkPhases) {
  for (const double v : {0.01, 0.1, 0.2}) {
    ASSERT_LT(std::sqrt(kJ * v), kA);  // the peak deceleration stays below the limit
    EXPECT_NEAR(jerk_limited_stopping_distance(v, 0, kA, kJ), v * std::sqrt(v / kJ), 1e-12);
  }
}

// Reaching the limit: distance v/2 (v/A + A/J) (a trapezoidal deceleration).
TEST(StoppingDistance, ReachingTheDecelerationLimitIsATrapezoid) {
  for (const double v : {0.5, 1.0, 2.0}) {
    ASSERT_GT(std::sqrt(kJ * v), kA);
    EXPECT_NEAR(jerk_limited_stopping_distance(v, 0, kA, kJ), 0.5 * v * (v / kA + kA / kJ), 1e-12);
  }
}

// Already decelerating by d with exactly the speed that removing d takes (v = d²/2J): the distance is
// that of the ramp alone, d³/(6 J²); with any less speed the deceleration cannot be removed in time.
TEST(StoppingDistance, ADecelerationThatCannotBeRemovedInTimeIsInfinite) {
  const double d = 5, v = d * d / (2 * kJ);
  EXPECT_NEAR(jerk_limited_stopping_distance(v * (1 + 1e-12), d, kA, kJ), d * d * d / (6 * kJ * kJ), 1e-12);
  EXPECT_TRUE(std::isinf(jerk_limited_stopping_distance(0.99 * v, d, kA, kJ)));
}

TEST(PathLimit, IsTheJointLimitOverItsRateAlongThePath) {
  Problem p = line(11);
  p.samples[3].joints[0].dq = 0.5;
  EXPECT_DOUBLE_EQ(path_limit(p, p.samples[3], &JointLimit::jerk), 2 * kJ);
  EXPECT_DOUBLE_EQ(path_limit(p, p.samples[4], &JointLimit::acceleration), kA);
  p.samples[5].joints[0].dq = 0;  // no joint moves: no limit
  EXPECT_TRUE(std::isinf(path_limit(p, p.samples[5], &JointLimit::velocity)));
}

// Cruising (z' = z'' = 0) at speed v: the ranking sheds with kSheddingJerkShare of J and needs the
// stopping distance plus the next interval's travel. Safe with a fifth to spare, unsafe with a
// fifth too little.
TEST(SafetyRanking, ACruiseIsSafeExactlyWhileItsStoppingDistanceFits) {
  const Problem p = line();
  const SecondOrderResult envelope = solve_second_order(p);
  ASSERT_TRUE(envelope.feasible);
  const SafetyRanking ranking(p, envelope.z_controllable);
  const double J = SafetyRanking::kSheddingJerkShare * kJ;
  for (const double v : {0.5, 1.0, 1.5}) {
    const double D = jerk_limited_stopping_distance(v, 0, kA, J) + v * (p.h() / v);
    const ZState cruise{v * v, 0, 0};
    EXPECT_TRUE(ranking.safe(1 - 1.2 * D, cruise)) << "v = " << v;
    EXPECT_FALSE(ranking.safe(1 - 0.8 * D, cruise)) << "v = " << v;
  }
}

// Accelerating at s̈ = a: shedding it at J' = kSheddingJerkShare J, the speed peaks at v + a²/2J',
// past the velocity limit from 0.95 of it; the same speed without the acceleration is safe.
TEST(SafetyRanking, AnAccelerationThatOvershootsTheEnvelopeIsUnsafe) {
  const Problem p = line();
  const SecondOrderResult envelope = solve_second_order(p);
  const SafetyRanking ranking(p, envelope.z_controllable);
  const double s = 0.5, v = 0.95 * kV, a = kA;
  EXPECT_TRUE(ranking.safe(s, {v * v, 0, 0}));
  EXPECT_FALSE(ranking.safe(s, {v * v, 2 * a, 0}));
  EXPECT_TRUE(ranking.safe(s, {0.5 * v * v, 2 * a, 0}));  // slower: the peak stays below
}

TEST(SafetyRanking, AboveTheControllableEnvelopeNothingIsSafe) {
  const Problem p = line();
  const SecondOrderResult envelope = solve_second_order(p);
  const SafetyRanking ranking(p, envelope.z_controllable);
  const double s = 0.9, zc = envelope.z_controllable[900];
  EXPECT_NEAR(zc, 2 * kA * (1 - s), 1e-9);  // the trapezoid's braking parabola
  EXPECT_FALSE(ranking.safe(s, {1.01 * zc, -2 * kA, 0}));
  EXPECT_TRUE(ranking.safe(s, {0.5 * zc, -kA, 0}));
}

TEST(SafetyRanking, WithoutAnEnvelopeEveryStateIsSafe) {
  const Problem p = line();
  const std::vector<double> none;
  const SafetyRanking ranking(p, none);
  EXPECT_TRUE(ranking.safe(0.999, {kV * kV, 2 * kA, 0}));
}

}  // namespace
}  // namespace cograsp::planner
