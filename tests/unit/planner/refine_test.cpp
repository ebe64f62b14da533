// The refinement after DP3 (planner/refine.hpp): never slower than DP3, every constraint held at
// every checkpoint (checked independently, segment by segment), z, z', z'' continuous also where
// the refined cubics meet DP3's start and stop, smoother than DP3, and DP3's profile left alone
// when it does not hold for the problem given.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/segment_check.hpp"
#include "planner_host/planner/verify.hpp"
#include "tests/support/joint_space_scenario.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"
#include "tests/unit/planner/double_s.hpp"

namespace cograsp::planner {
namespace {

// A joint-space scenario through `waypoints` (linear, or a quintic spline through more than two).
std::string scenario(const std::string& name, const std::vector<std::array<double, 6>>& waypoints,
                     const std::array<double, 6>& v, const std::array<double, 6>& a, const std::array<double, 6>& j,
                     const std::string& robot = "racer3", const std::vector<double>& torque = {}) {
  return test::joint_space_scenario("refine_" + name, waypoints, {v, a, j, torque}, robot);
}

// The plan with every jerk limit × 1000 (jerk never active), and how far above its second-order
// bound it is (gap, relative).
PlanResult jerk_free_plan(PlanTask& task, double& gap) {
  PlanOptions o;
  o.jerk_scale = 1000;
  PlanResult r = make_plan(task, o);
  gap = r.profile.duration_s / r.bound.duration_s - 1;
  std::printf("refined %.5f s, DP3 %.5f s, bound %.5f s: %+.3f %%\n", r.profile.duration_s, r.dp3_profile.duration_s,
              r.bound.duration_s, 100 * gap);
  return r;
}

std::string random_case(std::mt19937& rng, int n, int waypoints) {
  std::uniform_real_distribution<double> q(-1.0, 1.0), v(2, 8), a(10, 60), j(200, 4000);
  std::vector<std::array<double, 6>> w(waypoints);
  std::array<double, 6> V, A, J;
  for (int i = 0; i < 6; ++i) {
    for (auto& p : w) p[i] = q(rng);
    V[i] = v(rng), A[i] = a(rng), J[i] = j(rng);
  }
  return scenario("case" + std::to_string(n), w, V, A, J);
}

// Every segment of a profile against every constraint: DP3's start and stop by DP3's own check,
// the cubics at every checkpoint including both ends (z'' may jump at a knot), where a use of a
// limit up to 1 + 1e-9 is rounding (DP3 rides its limits exactly).
bool holds(const Problem& p, const SpeedProfile& prof) {
  for (std::size_t k = 0; k < prof.segments.size(); ++k) {
    const Segment& seg = prof.segments[k];
    const int first = static_cast<int>(std::lround(prof.segment_start[k] / p.h()));
    const int n = static_cast<int>(std::lround(seg.length() / p.h()));
    if (seg.shape() != Segment::Shape::polynomial) {
      if (!segment_feasible(p, first, n, seg, true)) return false;
      continue;
    }
    for (int c = 0; c <= p.N_ch; ++c) {
      const ZState z = seg.at(c * p.h() / p.N_ch);
      if (!(p.worst(p.sample(first, c), z.z, z.dz, z.ddz).value <= 1 + 1e-9)) return false;
    }
  }
  return true;
}

// Each segment begins with the z and z' the one before it ends with.
void expect_joined(const std::vector<Segment>& seg) {
  for (std::size_t k = 1; k < seg.size(); ++k) {
    const ZState a = seg[k - 1].end(), b = seg[k].at(0);
    EXPECT_NEAR(a.z, b.z, 1e-9 * (1 + b.z)) << k;
    EXPECT_NEAR(a.dz, b.dz, 1e-7 * (1 + std::abs(b.dz))) << k;
  }
}

PlanResult plan(const std::string& scenario_file, bool refine) {
  auto task = load_plan_task(scenario_file);
  PlanOptions o;
  o.refine = refine;
  return make_plan(*task, o);
}

TEST(Refine, NeverSlowerThanDp3AndHoldsAtEveryCheckpoint) {
  std::mt19937 rng(2026);
  int faster = 0;
  for (int n = 0; n < 6; ++n) {
    const std::string file = random_case(rng, n, n < 3 ? 2 : 4);
    const PlanResult dp3 = plan(file, false), r = plan(file, true);
    std::printf("case %d: DP3 %.5f s, refined %.5f s (%+.3f %%), z'' variation %.3g -> %.3g, %d steps\n", n,
                dp3.profile.duration_s, r.profile.duration_s, 100 * (r.profile.duration_s / dp3.profile.duration_s - 1),
                r.refine.dp3_ddz_variation, r.refine.ddz_variation, r.refine.steps_taken);
    EXPECT_LE(r.profile.duration_s, dp3.profile.duration_s * (1 + 1e-12));
    EXPECT_NEAR(r.refine.dp3_duration_s, dp3.profile.duration_s, 1e-12);
    EXPECT_TRUE(holds(r.problem, r.profile));
    faster += r.profile.duration_s < dp3.profile.duration_s;
    // The refined cubics continue DP3's start and end where its stop begins, in z and z' (z'', the
    // path jerk, may jump at a knot).
    const auto& seg = r.profile.segments;
    for (std::size_t k = 1; k < seg.size(); ++k) {
      const ZState a = seg[k - 1].end(), b = seg[k].at(0);
      EXPECT_NEAR(a.z, b.z, 1e-9 * (1 + b.z));
      EXPECT_NEAR(a.dz, b.dz, 1e-7 * (1 + std::abs(b.dz)));
    }
  }
  EXPECT_GT(faster, 0);  // the refinement does something
}

// The refinement's own verdict has two sides: a profile planned for jerk limits 5 % higher does not
// hold for the real ones (the independent check says so), and the refinement then leaves it alone.
TEST(Refine, LeavesAProfileThatDoesNotHoldAlone) {
  std::mt19937 rng(7);
  const std::string file = random_case(rng, 100, 2);
  auto task = load_plan_task(file);
  PlanOptions loose;
  loose.refine = false;
  loose.jerk_scale = 1.05;
  const PlanResult too_fast = make_plan(*task, loose);
  const PlanResult right = plan(file, false);
  ASSERT_TRUE(holds(right.problem, right.profile));
  ASSERT_FALSE(holds(right.problem, too_fast.profile));
  RefineReport rep;
  const SpeedProfile out = refine_profile(right.problem, too_fast.profile, RefineOptions{}, &rep);
  EXPECT_EQ(rep.steps_taken, 0);
  EXPECT_EQ(out.duration_s, too_fast.profile.duration_s);
}

// Straight lines whose double-S never reaches the acceleration limit, just reaches it, reaches it,
// cruises at the velocity limit, and mixes where different joints bind v, a and j, on both shipped
// robots: the refined plan against the closed-form double-S (seed 505, never used to tune).
enum class LineClass { jerk, just, acceleration, cruise, mixed };

struct LineCase {
  std::array<double, 6> q0, q1, v, a, j;
  double V = INFINITY, A = INFINITY, J = INFINITY;  // the path's limits (s moves by 1)
  std::array<int, 3> binding{};                     // the joint that sets each
};

LineCase draw_line(std::mt19937& rng) {
  std::uniform_real_distribution<double> q(-0.7, 0.7), u(-1, 1), v(1, 8), a(5, 60), lj(1.5, 3.7);
  const double spans[3] = {0.1, 0.5, 1.0};
  LineCase c;
  for (int i = 0; i < 6; ++i) {
    c.q0[i] = q(rng);
    c.q1[i] = std::clamp(c.q0[i] + u(rng) * spans[rng() % 3], -0.75, 0.75);
    c.v[i] = v(rng), c.a[i] = a(rng), c.j[i] = std::pow(10.0, lj(rng));
    const double d = std::abs(c.q1[i] - c.q0[i]);
    if (d < 1e-9) continue;
    const double lim[3] = {c.v[i] / d, c.a[i] / d, c.j[i] / d};
    double* path[3] = {&c.V, &c.A, &c.J};
    for (int k = 0; k < 3; ++k)
      if (lim[k] < *path[k]) *path[k] = lim[k], c.binding[k] = i;
  }
  return c;
}

LineClass class_of(const LineCase& c, bool& just) {
  const double Tj = c.A / c.J, Ta_full = c.V * c.J >= c.A * c.A ? Tj + c.V / c.A : 2 * std::sqrt(c.V / c.J);
  just = false;
  if (1 / c.V >= Ta_full) return LineClass::cruise;
  const double Ta = (c.A * c.A / c.J + std::sqrt(std::pow(c.A, 4) / (c.J * c.J) + 4 * c.A)) / (2 * c.A);
  if (Ta < 2 * Tj) return LineClass::jerk;
  just = Ta < 2.3 * Tj;
  return LineClass::acceleration;
}

LineCase line_of_class(std::mt19937& rng, LineClass want) {
  for (;;) {
    const LineCase c = draw_line(rng);
    bool just = false;
    const LineClass k = class_of(c, just);
    const std::set<int> joints(c.binding.begin(), c.binding.end());
    if (want == LineClass::mixed
            ? joints.size() == 3
            : (want == LineClass::just ? just : k == want && !(k == LineClass::acceleration && just)))
      return c;
  }
}

TEST(Refine, RandomLinesOfEveryClassOnBothRobotsComeWithinTwoPercent) {
  std::mt19937 rng(505);
  double sum = 0, worst = -INFINITY;
  int n = 0;
  for (const char* robot : {"racer3", "puma560"})
    for (LineClass k : {LineClass::jerk, LineClass::just, LineClass::acceleration, LineClass::cruise, LineClass::mixed})
      for (int i = 0; i < 2; ++i) {
        const LineCase c = line_of_class(rng, k);
        const std::string file =
            scenario(std::string(robot) + "_line" + std::to_string(n), {c.q0, c.q1}, c.v, c.a, c.j, robot);
        const PlanResult r = plan(file, true);
        const double T = test::double_s_duration(1.0, c.V, c.A, c.J), gap = r.profile.duration_s / T - 1;
        std::printf("%s class %d: refined %.5f s, DP3 %.5f s, double-S %.5f s: %+.2f %% (DP3 %+.2f %%)\n", robot,
                    static_cast<int>(k), r.profile.duration_s, r.refine.dp3_duration_s, T, 100 * gap,
                    100 * (r.refine.dp3_duration_s / T - 1));
        EXPECT_GE(gap, -0.005);  // below it only by checking the limits at checkpoints
        EXPECT_LE(gap, 0.02);
        EXPECT_TRUE(holds(r.problem, r.profile));
        sum += gap, worst = std::max(worst, gap), ++n;
      }
  std::printf("%d lines: mean %+.2f %%, worst %+.2f %%\n", n, 100 * sum / n, 100 * worst);
}

// A torque-limited Puma 560 line with the jerk limits x 1000 (seed 606 of the jerk-never-active
// study): DP3 ends it with one braking stop over 13 grid intervals, whose single cubic cannot
// follow the torque-limited braking. Its whole intervals before the final jerk phase join the
// chain, and the refined plan comes within 1 % of the second-order bound (+0.78 %; +0.85 % with the
// stop kept whole, and +1.43 % so before DP3's start could bend).
TEST(Refine, ALongBrakingStopIsRefinedWithTheChain) {
  const std::string file = scenario(
      "long_stop",
      {{0.0690045, -0.221518, -0.391885, 0.370239, -0.486194, -0.457624},
       {-0.329828, -0.388949, -0.642992, 0.14623, -0.570511, -0.433523}},
      {3.54792, 3.55317, 2.38693, 2.60468, 3.61118, 1.70748}, {19.0769, 24.3011, 14.573, 30.2251, 7.56516, 35.7554},
      {4000, 4000, 4000, 4000, 4000, 4000}, "puma560", {33.6096, 48.5082, 50.3021, 46.314, 50.7425, 46.8383});
  auto task = load_plan_task(file);
  PlanOptions o;
  o.jerk_scale = 1000;
  const PlanResult r = make_plan(*task, o);
  const Segment& dp3_stop = r.dp3_profile.segments.back();
  ASSERT_EQ(dp3_stop.shape(), Segment::Shape::stop);
  ASSERT_GT(dp3_stop.junction(), 2 * r.problem.h());  // the case this is about: a long braking cubic
  EXPECT_GT(r.profile.segments.size(), r.dp3_profile.segments.size());
  EXPECT_LT(r.profile.segments.back().length(), dp3_stop.length());
  EXPECT_TRUE(holds(r.problem, r.profile));
  const auto& seg = r.profile.segments;
  expect_joined(seg);
  double at = 0;
  for (std::size_t k = 0; k < seg.size(); ++k) {
    EXPECT_NEAR(r.profile.segment_start[k], at, 1e-12);
    at += seg[k].length();
  }
  EXPECT_NEAR(at, 1.0, 1e-12);
  const double gap = r.profile.duration_s / r.bound.duration_s - 1;
  std::printf("refined %.5f s, DP3 %.5f s, bound %.5f s: %+.2f %%\n", r.profile.duration_s, r.dp3_profile.duration_s,
              r.bound.duration_s, 100 * gap);
  EXPECT_LE(gap, 0.01);
}

// A torque-limited Puma 560 line with the jerk limits x 1000: a chain converged against the stop
// DP3 chose on its grid keeps the braking before it low (+0.493 % above the second-order bound).
// With the stop's entry free after that, the stop is made again from wherever the chain ends:
// +0.387 %. (The study's worst case, seed 909's +1.97 %, went to +1.22 %.)
TEST(Refine, TheStopsEntryMovesWithTheChain) {
  const std::string file = scenario(
      "stop_entry",
      {{0.4267, -0.0949, 0.1868, 0.1118, -0.6882, 0.4317}, {0.1930, -0.4612, -0.4145, 0.2448, -0.2830, -0.6895}},
      {3.9554, 3.4420, 3.5420, 3.3564, 3.7185, 1.5759}, {31.1566, 18.1570, 25.0488, 27.9191, 10.3165, 30.7485},
      {4000, 4000, 4000, 4000, 4000, 4000}, "puma560", {67.5300, 48.2100, 32.2000, 48.8700, 44.8600, 39.8200});
  auto task = load_plan_task(file);
  PlanOptions o;
  o.jerk_scale = 1000;
  const PlanResult r = make_plan(*task, o);
  RefineOptions fixed;
  fixed.move_stop = false;
  RefineReport fixed_report;
  const SpeedProfile kept = refine_profile(r.problem, r.dp3_profile, fixed, &fixed_report);
  EXPECT_EQ(fixed_report.stop_raises, 0);
  EXPECT_GT(r.refine.stop_raises, 0);
  EXPECT_TRUE(holds(r.problem, r.profile));
  const auto& seg = r.profile.segments;
  ASSERT_EQ(seg.back().shape(), Segment::Shape::stop);
  expect_joined(seg);
  // The stop begins higher than the one it replaced, where that one began.
  EXPECT_GT(seg.back().at(0).z, kept.segments.back().at(0).z);
  const double gap = r.profile.duration_s / r.bound.duration_s - 1;
  const double kept_gap = kept.duration_s / r.bound.duration_s - 1;
  std::printf("stop free %+.2f %%, stop kept %+.2f %% above the bound\n", 100 * gap, 100 * kept_gap);
  EXPECT_LT(gap, kept_gap - 5e-4);
  EXPECT_LT(gap, 0.0045);
}

// A Puma 560 quintic spline with the jerk limits x 1000 (seed 606 of the study): the path's
// curvature takes acceleration away as the speed grows, so one constant acceleration over the first
// grid interval after a vanishing jerk phase lost 40 ms there (+2.00 % above the second-order
// bound). DP3's start bent down to its end value takes it within 1 % (+0.31 %).
TEST(Refine, AStartFollowsACurvedPathOutOfRest) {
  const std::string file =
      scenario("bent_start",
               {{0.0902675, -0.15306, -0.371666, 0.513928, 0.0473581, 0.521129},
                {-0.216779, 0.471338, -0.123774, -0.545284, 0.21508, -0.244504},
                {0.204341, 0.292397, -0.433583, 0.228803, -0.542124, 0.199851},
                {0.341004, -0.00124072, 0.0687228, 0.467036, -0.132712, 0.626107}},
               {3.98608, 2.54275, 1.33656, 1.01445, 1.6431, 2.9477},
               {20.6828, 28.4576, 24.169, 28.1391, 27.2519, 10.1528}, {4000, 4000, 4000, 4000, 4000, 4000}, "puma560");
  auto task = load_plan_task(file);
  double gap = 0;
  const PlanResult r = jerk_free_plan(*task, gap);
  EXPECT_EQ(r.profile.segments.front().shape(), Segment::Shape::start);
  // Bent (the acceleration falls into the chain) or a cruise start (eased off to a cruise within
  // the interval), not the plain opening, whose acceleration is constant to its end.
  const Segment& start = r.profile.segments.front();
  EXPECT_TRUE(start.end().ddz < 0 || start.cruising());
  EXPECT_TRUE(holds(r.problem, r.profile));
  EXPECT_LE(gap, 0.01);
  // With the real jerk limits (4,000 rad/s³) the start bends too, and verify passes the plan.
  const PlanResult real = make_plan(*task, PlanOptions{});
  EXPECT_LT(real.profile.segments.front().end().ddz, 0.0);
  const std::string dir = test::scratch_path("cograsp_bent_start").string();
  write_plan(dir, *task, real, PlanOptions{});
  const VerifyReport v = verify_plan(dir);
  EXPECT_TRUE(v.passed()) << format_verify_report(v);
}

// A torque-limited Puma 560 line (issue 21's jerk-never-active study, seed 1414), jerk limits x 1000:
// the first joint's Coulomb friction leaves a tenth of its torque to accelerate with, and viscous
// friction takes that as the speed grows, so the optimal acceleration falls steeply out of rest.
// DP3's start (its acceleration constant, or falling linearly in σ) ends 21 % under the bound's z
// at the first grid point: +2.2 % above the bound with that start kept. Made again as a phased
// start whose end the LP moves with the chain: within 1 %.
TEST(Refine, AStartMadeAgainMovesWithTheChain) {
  const std::string file =
      scenario("moving_start",
               {{2.233914, -0.210524, -0.362498, 1.11416, 0.694918, 3.587916},
                {1.853815, 2.855722, -1.308692, 1.134193, -0.772435, -1.066578}},
               {1.6285, 3.5251, 2.4659, 1.4948, 1.83, 1.6713}, {22.9843, 16.2045, 26.296, 22.2824, 31.1036, 19.178},
               {4000, 4000, 4000, 4000, 4000, 4000}, "puma560", std::vector<double>(6, 57.5351));
  auto task = load_plan_task(file);
  double gap = 0;
  const PlanResult r = jerk_free_plan(*task, gap);
  RefineOptions kept_start;
  kept_start.move_start = false;
  RefineReport kept_report, report;
  const SpeedProfile kept = refine_profile(r.problem, r.dp3_profile, kept_start, &kept_report);
  const SpeedProfile moved = refine_profile(r.problem, r.dp3_profile, RefineOptions{}, &report);
  EXPECT_FALSE(kept_report.start_phased);
  EXPECT_EQ(kept_report.start_moves, 0);
  EXPECT_FALSE(kept.segments.front().phased());
  EXPECT_TRUE(report.start_phased);
  EXPECT_GT(report.start_moves, 0);
  EXPECT_TRUE(moved.segments.front().phased());
  EXPECT_EQ(moved.duration_s, r.profile.duration_s);  // what make_plan did
  EXPECT_TRUE(holds(r.problem, moved));
  expect_joined(moved.segments);
  const double kept_gap = kept.duration_s / r.bound.duration_s - 1;
  std::printf("start kept: %+.3f %%, moved: %+.3f %%\n", 100 * kept_gap, 100 * gap);
  EXPECT_GT(kept_gap, 0.015);
  EXPECT_LE(gap, 0.01);
  EXPECT_LE(moved.duration_s, r.dp3_profile.duration_s);
}

// A line that cruises at the velocity limit for 18 s on grid intervals of 0.19 s (the Racer 3's
// wrist turns ±47 rad), jerk limits × 1000: its start reaches the cruise and its stop brakes within
// a few hundredths of an interval. A start that still accelerates at the first grid point lost
// 142 ms there and the stop 54 ms (+1.07 % above the bound, session 23); the cruise shapes lose
// nothing the grid would not.
TEST(Refine, ALongCruiseStartsAndStopsInsideItsIntervals) {
  const std::string file = scenario(
      "long_cruise", {{0.3, 0.2, -1.0, 0.5, 0.4, -20.0}, {0.6, 0.5, -0.7, -0.5, -0.4, 20.0}},
      {3.0, 1.8, 1.0, 2.9, 1.9, 2.1}, {21.8, 5.0, 12.0, 9.6, 39.0, 34.7}, {4000, 4000, 4000, 4000, 4000, 4000});
  auto task = load_plan_task(file);
  double gap = 0;
  const PlanResult r = jerk_free_plan(*task, gap);
  EXPECT_GT(r.bound.duration_s, 15.0);
  EXPECT_TRUE(r.profile.segments.front().cruising());
  EXPECT_TRUE(r.profile.segments.back().cruising());
  EXPECT_TRUE(holds(r.problem, r.profile));
  EXPECT_LE(std::abs(gap), 1e-3);
}

// The progress hook sees every iteration and a t_e that never grows; one that throws stops the
// refinement (how the plan's --time-limit ends it).
TEST(Refine, ReportsEveryIterationAndStopsWhenItsHookThrows) {
  std::mt19937 rng(11);
  const PlanResult dp3 = plan(random_case(rng, 200, 2), false);
  RefineOptions o;
  std::vector<double> seen;
  o.progress = [&](int iteration, double duration_s) {
    EXPECT_EQ(iteration, static_cast<int>(seen.size()) + 1);
    seen.push_back(duration_s);
  };
  RefineReport rep;
  const SpeedProfile out = refine_profile(dp3.problem, dp3.profile, o, &rep);
  ASSERT_EQ(static_cast<int>(seen.size()), rep.iterations);
  ASSERT_GE(rep.iterations, 2);
  EXPECT_LE(seen.front(), dp3.profile.duration_s * (1 + 1e-12));
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i], seen[i - 1] * (1 + 1e-12));
  EXPECT_NEAR(seen.back(), out.duration_s, 1e-9 * out.duration_s);
  o.progress = [](int, double) { throw std::runtime_error("stop"); };
  EXPECT_THROW(refine_profile(dp3.problem, dp3.profile, o), std::runtime_error);
}

}  // namespace
}  // namespace cograsp::planner
