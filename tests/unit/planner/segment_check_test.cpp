// DP3's check of one segment (planner/segment_check.hpp) where the checkpoints do not see it all: a
// braking stop whose final jerk phase is shorter than the rounding of σ (the jerk limits × 1000 of
// issue 21's jerk-never-active study) holds, and its jerk at rest is still judged against the
// joints' limits; a smooth stop whose joint jerk peaks between its last checkpoint and rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/safety_ranking.hpp"
#include "planner_host/planner/segment_check.hpp"
#include "tests/support/joint_space_scenario.hpp"

namespace cograsp::planner {
namespace {

// A Puma 560 line with the given jerk limit on every joint.
Problem line(const std::string& name, double jerk) {
  const std::string file = test::joint_space_scenario(
      name, {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, {0.4, -0.3, 0.5, 0.2, -0.2, 0.3}},
      {{2, 2, 2, 2, 2, 2}, {20, 20, 20, 20, 20, 20}, {jerk, jerk, jerk, jerk, jerk, jerk}, {}, false}, "puma560", 50,
      500);
  return load_plan_task(file)->problem(50, 10);
}

// Into the last interval at z = 0.01, braking at z' = -0.01 / h (z linear to rest), as a stop over
// that interval with the path jerk the joints allow at rest.
Segment last_stop(const Problem& p, double path_jerk) {
  Segment s;
  EXPECT_TRUE(Segment::stop({0.01, -0.01 / p.h(), 0.0}, p.h(), s, path_jerk));
  return s;
}

TEST(SegmentCheck, AFinalJerkPhaseShorterThanTheRoundingOfSigmaHolds) {
  const Problem p = line("segment_check_fast_jerk", 4e6);
  const double J = path_limit(p, p.samples.back(), &JointLimit::jerk) * (1 - 1e-9);
  const Segment s = last_stop(p, J);
  std::array<double, 5> jumps{};
  ASSERT_EQ(s.jumps(jumps), 1);
  // The case: the phase's distance J τ³/6 is below 1e-12 of h, the step the check takes past a jump.
  ASSERT_LT(s.length() - jumps[0], 1e-12 * s.length());
  EXPECT_TRUE(segment_feasible(p, p.N_s - 2, 1, s, true));
  // The same stop checked against joints whose jerk allows a thousandth of it at rest.
  const Problem slow = line("segment_check_slow_jerk", 4e3);
  EXPECT_FALSE(segment_feasible(slow, p.N_s - 2, 1, s, true));
  EXPECT_TRUE(segment_feasible(slow, p.N_s - 2, 1, s, false));
}

// The largest use of a jerk limit by a segment at σ, with the coefficients of sample x.
double jerk_use(const Problem& p, const Sample& x, const Segment& s, double sigma) {
  const ZState z = s.at(sigma);
  double use = 0;
  for (int j = 0; j < p.n_joints; ++j)
    use = std::max(use, std::abs(x.joints[j].jerk_over_rz(z.z, z.dz, z.ddz) * std::sqrt(z.z)) / p.limits[j].jerk);
  return use;
}

TEST(SegmentCheck, AJointJerkPeakBetweenTheLastCheckpointAndRestIsSeen) {
  // A curved Puma 560 path (a quintic spline from issue 21's study, seed 1414), smooth stops into
  // its last interval.
  const std::string file =
      test::joint_space_scenario("segment_check_spline",
                                 {{2.063227, -0.283088, -2.575136, 0.299978, 1.298262, 2.363744},
                                  {0.403105, 2.468403, -2.371425, 0.135592, -0.950302, -0.837731},
                                  {-0.247161, 1.037546, -2.507836, 2.271546, -0.793803, -1.37364},
                                  {-0.429382, 0.076408, -2.480009, -0.689513, -1.021886, -1.955201}},
                                 {{3.3894, 1.273, 1.0765, 3.3307, 2.1757, 2.0968},
                                  {9.0878, 27.9375, 16.9293, 32.9413, 33.6813, 13.7175},
                                  {4000, 4000, 4000, 4000, 4000, 4000},
                                  {},
                                  false},
                                 "puma560", 50, 500);
  const Problem base = load_plan_task(file)->problem(50, 10);
  const double h = base.h();
  const int k = base.N_s - 2, N = base.N_ch;
  Segment s;
  ASSERT_TRUE(Segment::stop({0.01, -0.009 / h, -20}, h, s, 0.0));
  // The uses at the checkpoints and at rest, and the largest in time between the last checkpoint
  // and rest (400 instants, with the rest sample's coefficients).
  double at_checkpoints = 0, between = 0;
  for (int c = 1; c < N; ++c)
    at_checkpoints = std::max(at_checkpoints, jerk_use(base, base.sample(k, c), s, c * h / N));
  for (int j = 0; j < base.n_joints; ++j)
    at_checkpoints =
        std::max(at_checkpoints, std::abs(base.samples.back().joints[j].dq * s.path_jerk(h)) / base.limits[j].jerk);
  const double t0 = s.time_to(h - h / N), T = s.duration();
  for (int i = 1; i < 400; ++i)
    between = std::max(between, jerk_use(base, base.samples.back(), s, s.sigma_at_time(t0 + (T - t0) * i / 400)));
  ASSERT_GT(between, 1.02 * at_checkpoints);  // the case: a peak that only the inside shows
  // Jerk limits that the checkpoints and rest keep but the peak exceeds, and limits above it.
  for (const auto& [scale, holds] : {std::pair{0.5 * (at_checkpoints + between), false}, {1.01 * between, true}}) {
    Problem p = base;
    for (auto& l : p.limits) l.jerk *= scale;
    EXPECT_EQ(segment_feasible(p, k, 1, s, true), holds) << scale;
  }
}

}  // namespace
}  // namespace cograsp::planner
