// DP3's check of one segment (planner/segment_check.hpp) where the path jerk jumps: a braking stop
// whose final jerk phase is shorter than the rounding of σ (the jerk limits × 1000 of issue 21's
// jerk-never-active study) holds, and its jerk at rest is still judged against the joints' limits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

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

}  // namespace
}  // namespace cograsp::planner
