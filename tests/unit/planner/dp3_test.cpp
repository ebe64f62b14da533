// DP3 against closed-form solutions: straight joint-space lines under velocity, acceleration and jerk
// limits are double-S motions of the path parameter; with the jerk limits made very large DP3 meets
// the second-order optimum; the segments keep z, z', z'' continuous.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/verify.hpp"
#include "tests/support/joint_space_scenario.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"
#include "tests/unit/planner/double_s.hpp"

namespace cograsp::planner {
namespace {

struct Line {
  std::array<double, 6> q0, q1, v, a, j;
};

std::string joint_scenario(const std::string& name, const Line& l, int N_s, int N_z) {
  return test::joint_space_scenario(name, {l.q0, l.q1}, {l.v, l.a, l.j, {}}, "racer3", N_s, N_z);
}

// The path parameter's own limits: s moves by 1 while joint i moves by Δq_i.
struct PathLimits {
  double v = INFINITY, a = INFINITY, j = INFINITY;
};
PathLimits path_limits(const Line& l) {
  PathLimits p;
  for (int i = 0; i < 6; ++i) {
    const double d = std::abs(l.q1[i] - l.q0[i]);
    if (d < 1e-12) continue;
    p.v = std::min(p.v, l.v[i] / d), p.a = std::min(p.a, l.a[i] / d), p.j = std::min(p.j, l.j[i] / d);
  }
  return p;
}
double closed_form(const Line& l) {
  const PathLimits p = path_limits(l);
  return test::double_s_duration(1.0, p.v, p.a, p.j);
}

Line random_line(std::mt19937& rng) {
  std::uniform_real_distribution<double> q(-1.0, 1.0), v(2, 8), a(10, 60), j(200, 4000);
  Line l;
  for (int i = 0; i < 6; ++i) l.q0[i] = q(rng), l.q1[i] = q(rng), l.v[i] = v(rng), l.a[i] = a(rng), l.j[i] = j(rng);
  return l;
}

// The closed-form double-S duration is the optimum for a straight line: DP3 may not beat it (other
// than by checking the limits at checkpoints only), nor the second-order bound, and it comes within
// 2 % of it (issue 5, N_s = 100, N_z = 1000).
TEST(Dp3, StraightLinesComeWithinTwoPercentOfTheDoubleSOptimum) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 4; ++trial) {
    const Line l = random_line(rng);
    auto task = load_plan_task(joint_scenario("line" + std::to_string(trial), l, 100, 1000));
    const PlanResult r = make_plan(*task, PlanOptions{});
    const double T = closed_form(l);
    std::printf("line %d: DP3 %.5f s, double-S %.5f s (%+.2f %%), second order %.5f s\n", trial, r.profile.duration_s,
                T, 100 * (r.profile.duration_s / T - 1), r.bound.duration_s);
    EXPECT_GE(r.profile.duration_s, 0.995 * T);
    EXPECT_LE(r.profile.duration_s, 1.02 * T);
    EXPECT_GE(r.profile.duration_s, 0.995 * r.bound.duration_s);
    EXPECT_LE(r.bound.duration_s, T * 1.005);  // the bound without jerk limits is below the jerk-limited optimum
  }
}

// A line whose path limits are (V, A, J): joint 1 moves 1 rad under them, the others move less under
// looser limits and never bind.
Line single_joint_line(const std::array<double, 3>& limits) {
  const auto [V, A, J] = limits;
  Line l;
  for (int i = 0; i < 6; ++i) {
    l.q0[i] = -0.5, l.q1[i] = i == 0 ? 0.5 : -0.5 + 0.1 * i;
    l.v[i] = i == 0 ? V : 4 * V, l.a[i] = i == 0 ? A : 4 * A, l.j[i] = i == 0 ? J : 4 * J;
  }
  return l;
}

// DP3's t_e on each line against its optimum T: not below it (but for the checkpoints) and at most
// `tolerance` above it.
template <class Optimum>
void expect_near_optimum(const std::string& name, const std::array<std::array<double, 3>, 4>& limits, Optimum optimum,
                         double tolerance) {
  for (std::size_t n = 0; n < limits.size(); ++n) {
    const Line l = single_joint_line(limits[n]);
    auto task = load_plan_task(joint_scenario(name + std::to_string(n), l, 100, 1000));
    const PlanResult r = make_plan(*task, PlanOptions{});
    const double T = optimum(l);
    std::printf("%s %zu: DP3 %.5f s, optimum %.5f s (%+.2f %%)\n", name.c_str(), n, r.profile.duration_s, T,
                100 * (r.profile.duration_s / T - 1));
    EXPECT_GE(r.profile.duration_s, 0.995 * T);
    EXPECT_LE(r.profile.duration_s, (1 + tolerance) * T);
  }
}

// Lines that accelerate straight into braking, without reaching their velocity limit: the path
// limits (V, A, J) of four random lines on which DP3 with one arrival per node ended 5.6 … 9.6 %
// above the double-S (its lineage that rode the jerk limit lost every safe continuation).
TEST(Dp3, LinesThatAccelerateStraightIntoBrakingComeWithinTwoPercent) {
  expect_near_optimum(
      "braking_line",
      {{{5.291, 33.305, 847.85}, {8.728, 39.483, 1701.27}, {9.229, 55.417, 1598.83}, {6.802, 40.388, 1731.77}}},
      closed_form, 0.02);
}

// With very large jerk limits, lines that cruise at their velocity limit: the path limits of four
// random lines that ended 1.5 … 2.0 % above the second-order optimum while DP3 could settle only to
// z' = 0, not to braking at the acceleration limit (they began to brake a tenth of the path early).
TEST(Dp3, WithVeryLargeJerkLimitsACruiseTurnsIntoBrakingInTime) {
  expect_near_optimum(
      "cruise_line",
      {{{3.407, 14.727, 701361}, {5.291, 33.305, 847847}, {1.670, 18.838, 672581}, {2.573, 15.519, 1579123}}},
      [](const Line& l) {
        const PathLimits p = path_limits(l);
        return test::trapezoid_duration(1.0, p.v, p.a);
      },
      0.01);
}

// With the jerk limits made 1000 times larger the same lines are second-order problems, whose optimum
// is the trapezoidal profile in closed form: DP3 comes within 1 % of it, and the reachability bound
// agrees with it (issue 5).
TEST(Dp3, WithVeryLargeJerkLimitsTheSecondOrderOptimumIsMet) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 4; ++trial) {
    Line l = random_line(rng);
    for (double& j : l.j) j *= 1000;
    auto task = load_plan_task(joint_scenario("line_j" + std::to_string(trial), l, 100, 1000));
    const PlanResult r = make_plan(*task, PlanOptions{});
    const PathLimits p = path_limits(l);
    const double T = test::trapezoid_duration(1.0, p.v, p.a);
    std::printf("line %d, jerk x1000: DP3 %.5f s, second order %.5f s (closed form %.5f s, DP3 %+.2f %%)\n", trial,
                r.profile.duration_s, r.bound.duration_s, T, 100 * (r.profile.duration_s / T - 1));
    EXPECT_NEAR(r.bound.duration_s, T, 1e-4 * T);  // z linear between samples: exact but for its switches (< 1e-5)
    EXPECT_GE(r.profile.duration_s, 0.995 * T);
    EXPECT_LE(r.profile.duration_s, 1.01 * T);
  }
}

// verify on straight lines with small (tens of rad/s³) and large jerk limits, both ways: the plan as
// made passes (with ten digits in trajectory.csv the rounding of q alone gave small limits 1.04 to
// 1.17 of their jerk), and a plan made with every jerk limit 5 % above the real one fails on a jerk
// and on nothing else.
TEST(Dp3, VerifyJudgesSmallAndLargeJerkLimitsBothWays) {
  for (const double jerk : {30.0, 3000.0}) {
    Line l{};
    for (int i = 0; i < 6; ++i) {
      l.q0[i] = -0.4 + 0.1 * i, l.q1[i] = 0.5 - 0.05 * i;
      l.v[i] = 2, l.a[i] = 20, l.j[i] = jerk * (1 + 0.1 * i);
    }
    auto task = load_plan_task(joint_scenario("verify_j" + std::to_string(static_cast<int>(jerk)), l, 100, 1000));
    for (const double scale : {1.0, 1.05}) {
      PlanOptions o;
      o.jerk_scale = scale;
      const PlanResult r = make_plan(*task, o);
      const std::string dir =
          test::scratch_path("cograsp_verify_jerk_" + std::to_string(static_cast<int>(jerk * scale))).string();
      write_plan(dir, *task, r, o);
      const VerifyReport v = verify_plan(dir);
      double worst_jerk = 0, worst_other = 0;
      for (const LimitUse& u : v.uses)
        (u.constraint.rfind("jerk", 0) == 0 ? worst_jerk : worst_other) =
            std::max(u.constraint.rfind("jerk", 0) == 0 ? worst_jerk : worst_other, u.worst);
      std::printf(
          "jerk limits from %g rad/s^3, planned x%.2f: worst jerk use %.4f, others %.4f; rounding %.3g rad/s^3\n", jerk,
          scale, worst_jerk, worst_other, v.jerk_rounding_rad_s3);
      EXPECT_LE(worst_other, 1.01) << format_verify_report(v);
      EXPECT_LT(v.jerk_rounding_of_limit, 1e-4) << "trajectory.csv must carry q to the last bit";
      // The report says when the plan was made with scaled jerk limits, and only then.
      EXPECT_EQ(format_verify_report(v).find("--jerk-scale") != std::string::npos, scale != 1.0);
      EXPECT_EQ(verify_report_json(v)["jerk_scale"].get<double>(), scale);
      if (scale == 1.0) {
        EXPECT_TRUE(v.passed()) << format_verify_report(v);
      } else {
        EXPECT_FALSE(v.passed()) << format_verify_report(v);
        EXPECT_GT(worst_jerk, 1.03);
      }
    }
  }
}

// The chosen profile keeps z, z' and z'' continuous where segments meet: each segment starts from the
// state its predecessor ends with, so what differs is the rounding of a cubic evaluated at σ = h,
// amplified by 1/h for z' and 1/h² for z''.
TEST(Dp3, ProfileIsContinuousInZAndItsFirstTwoDerivatives) {
  std::mt19937 rng(3);
  const Line l = random_line(rng);
  auto task = load_plan_task(joint_scenario("continuity", l, 60, 600));
  PlanOptions dp3_only;  // the refinement lets z'' jump at knots (refine_test.cpp)
  dp3_only.refine = false;
  const PlanResult r = make_plan(*task, dp3_only);
  const auto& seg = r.profile.segments;
  ASSERT_GE(seg.size(), 3u);
  for (std::size_t k = 1; k + 1 < seg.size(); ++k) {
    const ZState a = seg[k - 1].end(), b = seg[k].at(0);
    EXPECT_NEAR(a.z, b.z, 1e-9 * (1 + b.z));
    EXPECT_NEAR(a.dz, b.dz, 1e-7 * (1 + std::abs(b.dz)));
    EXPECT_NEAR(a.ddz, b.ddz, 1e-5 * (1 + std::abs(b.ddz)));
    EXPECT_NEAR(r.profile.segment_start[k - 1] + seg[k - 1].length(), r.profile.segment_start[k], 1e-12);
  }
}

// The segments against their closed forms: tolerances are rounding of the values involved (the
// time integrals, by Gauss-Legendre, exact for these shapes to 1e-12 ... 1e-9).
TEST(Segment, CubicContinuesAndStartStopAreExact) {
  const ZState from{4.0, 3.0, -20.0};
  const Segment c = Segment::cubic(from, 4.5, 0.01);
  EXPECT_NEAR(c.at(0).z, 4.0, 1e-15);
  EXPECT_NEAR(c.at(0).dz, 3.0, 1e-15);
  EXPECT_NEAR(c.at(0).ddz, -20.0, 1e-12);
  EXPECT_NEAR(c.end().z, 4.5, 1e-12);
  // Time of a segment with z constant is h / √z.
  EXPECT_NEAR(Segment::cubic({4.0, 0, 0}, 4.0, 0.01).duration(), 0.01 / 2, 1e-15);
  // The start: s = j t³/6 reaches σ = h at T = 3h/√z, and z grows as σ^(4/3).
  const Segment s = Segment::start(9.0, 0.02);
  EXPECT_NEAR(s.duration(), 3 * 0.02 / 3.0, 1e-15);
  EXPECT_NEAR(s.at(0.01).z / s.at(0.02).z, std::pow(0.5, 4.0 / 3), 1e-12);
  EXPECT_NEAR(s.sigma_at_time(s.time_to(0.013)), 0.013, 1e-14);
  // The stop continues its entry state exactly and comes to rest.
  Segment st;
  ASSERT_TRUE(Segment::stop({9.0, -300.0, 500.0}, 0.02, st));
  EXPECT_NEAR(st.at(0).z, 9.0, 1e-9);
  EXPECT_NEAR(st.at(0).dz, -300.0, 1e-7);
  EXPECT_NEAR(st.at(0).ddz, 500.0, 1e-5);
  EXPECT_NEAR(st.at(0.02 - 1e-12).z, 0.0, 1e-6);
  EXPECT_NEAR(st.sigma_at_time(st.time_to(0.011)), 0.011, 1e-12);
}

// A start with a jerk given: the opening of a double-S motion from rest, in closed form. Jerk J for
// t1, acceleration a1 = J t1 after it: ṡ = J t1²/2 + a1 (t - t1), s = J t1³/6 + ... Chosen here:
// J = 800, t1 = 0.01 s, run 0.05 s; then z_end and h follow, and the segment must find t1 again.
TEST(Segment, StartWithAJerkIsTheOpeningOfADoubleS) {
  const double J = 800, t1 = 0.01, T = 0.05, a1 = J * t1;
  const double v1 = 0.5 * J * t1 * t1, s1 = J * t1 * t1 * t1 / 6;
  const double v = v1 + a1 * (T - t1), h = s1 + v1 * (T - t1) + 0.5 * a1 * (T - t1) * (T - t1);
  const Segment st = Segment::start(v * v, h, J);
  EXPECT_NEAR(st.duration(), T, 1e-12);
  EXPECT_NEAR(st.junction(), s1, 1e-12);
  EXPECT_NEAR(st.end().z, v * v, 1e-9);
  EXPECT_NEAR(st.end().dz, 2 * a1, 1e-9);  // z' = 2 s̈
  EXPECT_EQ(st.end().ddz, 0.0);            // constant acceleration: z'' = 2 s⃛ / ṡ = 0
  EXPECT_NEAR(st.at(s1).z, v1 * v1, 1e-12);
  EXPECT_NEAR(st.at(s1 * (1 + 1e-9)).z, v1 * v1, 1e-9);  // z continuous at the switch, and z'
  EXPECT_NEAR(st.at(s1).dz, st.at(s1 * (1 + 1e-9)).dz, 1e-6);
  EXPECT_EQ(st.path_jerk(0.5 * s1), J);
  EXPECT_EQ(st.path_jerk(0.5 * (s1 + h)), 0.0);
  for (double t : {0.004, t1, 0.03, T}) EXPECT_NEAR(st.time_to(st.sigma_at_time(t)), t, 1e-12) << t;
  // Faster than constant jerk over the same h and end speed (3h/v), slower than constant
  // acceleration from rest (2h/v).
  EXPECT_LT(st.duration(), Segment::start(v * v, h).duration());
  EXPECT_GT(st.duration(), 2 * h / v);
  // A jerk too small to reach z_end within h: constant jerk, the one that just reaches it.
  EXPECT_EQ(Segment::start(v * v, h, 1.0).duration(), Segment::start(v * v, h).duration());
}

// A braking stop: the end of a double-S motion, in closed form. From speed v0 under constant
// deceleration a, hold it until ṡ = a²/(2J), then jerk J for tb = a/J to rest. The segment is given
// that entry state and the distance, and must find the same junction, cubic (here z linear: c3 = 0)
// and duration; its time mapping must invert, and it is faster than the smooth form.
TEST(Segment, BrakingStopIsTheEndOfADoubleS) {
  const double J = 600, a = 12, v0 = 2.5;
  const double tb = a / J, v1 = 0.5 * J * tb * tb, sigma_b = J * tb * tb * tb / 6;
  const double sigma_a = (v0 * v0 - v1 * v1) / (2 * a), h = sigma_a + sigma_b;
  const double T = (v0 - v1) / a + tb;
  Segment st;
  ASSERT_TRUE(Segment::stop({v0 * v0, -2 * a, 0.0}, h, st, J));
  EXPECT_NEAR(st.duration(), T, 1e-9);
  EXPECT_NEAR(st.junction(), sigma_a, 1e-9);
  EXPECT_NEAR(st.at(0.5 * sigma_a).z, v0 * v0 - a * sigma_a, 1e-9);  // z linear: z = v0² - 2 a σ
  EXPECT_NEAR(st.at(0.5 * sigma_a).ddz, 0.0, 1e-6);
  EXPECT_NEAR(st.at(sigma_a).z, v1 * v1, 1e-9);  // z and z' continuous at the junction
  EXPECT_NEAR(st.at(sigma_a * (1 + 1e-12)).z, v1 * v1, 1e-9);
  EXPECT_NEAR(st.at(sigma_a * (1 + 1e-12)).dz, -2 * a, 1e-6);
  EXPECT_EQ(st.path_jerk(0.5 * (sigma_a + h)), J);
  EXPECT_NEAR(st.path_jerk(0.5 * sigma_a), 0.0, 1e-6);
  EXPECT_EQ(st.at(h).z, 0.0);
  for (double t : {0.01, (v0 - v1) / a, T - 0.2 * tb, T}) EXPECT_NEAR(st.time_to(st.sigma_at_time(t)), t, 1e-9) << t;
  Segment smooth;
  ASSERT_TRUE(Segment::stop({v0 * v0, -2 * a, 0.0}, h, smooth));
  EXPECT_LT(st.duration(), smooth.duration());
}

// Where DP3 finds no motion although every limit holds at some speed, the plan asks the
// second-order problem on the same checkpoints. A Puma 560 line whose torque limit (joint 2 at 27 N m)
// cannot stop it before s = 1 from anywhere past s = 0.604: no grid will help, and the message says
// so; the 1,000-wiggle path of cli.plan_infeasible_between_speeds is the other side (a motion
// without jerk limits exists, so a finer grid may find one).
TEST(Plan, WhenNoMotionExistsWithoutJerkLimitsEitherTheMessageSaysNoGridWillHelp) {
  const std::string file = test::joint_space_scenario("cannot_stop",
                                                      {{-0.22636, 0.384806, -0.650284, 0.163862, 0.663978, -0.678357},
                                                       {-0.0702909, -0.495923, 0.455793, -0.6624, 0.0644984, 0.389709}},
                                                      {{1.99998, 1.04247, 1.9141, 2.61367, 3.35773, 2.72132},
                                                       {16.5064, 28.3053, 8.68166, 33.5637, 26.1604, 28.6123},
                                                       {4000, 4000, 4000, 4000, 4000, 4000},
                                                       {38.6185, 26.6816, 43.8957, 38.4188, 35.4544, 56.9728}},
                                                      "puma560");
  auto task = load_plan_task(file);
  try {
    make_plan(*task, PlanOptions{});
    FAIL() << "planned a motion that cannot stop";
  } catch (const Infeasibility& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot come to rest at the end"), std::string::npos) << m;
    EXPECT_NE(m.find("none exists without jerk limits either: from s = 0.6"), std::string::npos) << m;
    EXPECT_EQ(m.find("may find one"), std::string::npos) << m;
  }
}

// A bent start: the jerk phase to 2.5 times the plain opening's acceleration, then z quadratic down
// to z_end at h. z and z' continue at the junction, its time is ∫ dσ/√z (recomputed here by
// Simpson's rule) and time and distance invert each other; a boost of 1, or one
// too small to need bending down, gives none.
TEST(Segment, ABentStartBendsDownToItsEndValueInItsOwnTime) {
  const double J = 4e5, h = 0.01, z_end = 0.04;
  Segment bent;
  const Segment plain = Segment::start(z_end, h, J);
  ASSERT_TRUE(plain.bend(z_end, 2.5, bent));
  const double s1 = bent.junction();
  ASSERT_GT(s1, plain.junction());
  ASSERT_LT(s1, h);
  EXPECT_NEAR(bent.end().z, z_end, 1e-15);
  EXPECT_LT(bent.end().ddz, 0.0);
  EXPECT_NEAR(bent.at(s1 * (1 + 1e-9)).z, bent.at(s1).z, 1e-9);
  EXPECT_NEAR(bent.at(s1 * (1 + 1e-9)).dz, bent.at(s1).dz, 1e-6 * bent.at(s1).dz);
  EXPECT_NEAR(bent.at(s1 * (1 + 1e-9)).dz, 2.5 * plain.at(h).dz, 1e-6 * plain.at(h).dz);  // 2.5 a
  // Simpson's rule on 200 panels in each of 50 bands halving towards s1, where z is smallest.
  double t = 0;
  for (int band = 0; band < 50; ++band) {
    const double lo = s1 + (h - s1) * std::ldexp(1.0, -band - 1), hi = s1 + (h - s1) * std::ldexp(1.0, -band);
    for (int i = 0; i < 200; ++i) {
      const double a = lo + (hi - lo) * i / 200, b = lo + (hi - lo) * (i + 1) / 200;
      t += (b - a) / 6 *
           (1 / std::sqrt(bent.at(a).z) + 4 / std::sqrt(bent.at(0.5 * (a + b)).z) + 1 / std::sqrt(bent.at(b).z));
    }
  }
  EXPECT_NEAR(bent.duration() - bent.time_to(s1), t, 1e-9 * t);
  EXPECT_NEAR(bent.time_to(h), bent.duration(), 1e-12);
  for (const double f : {0.1, 0.5, 0.9, 1.0}) {
    const double tt = f * bent.duration();
    EXPECT_NEAR(bent.time_to(bent.sigma_at_time(tt)), tt, 1e-9 * bent.duration()) << f;
  }
  EXPECT_LT(bent.path_jerk(0.5 * (s1 + h)), 0.0);  // the acceleration falls after the jerk phase
  EXPECT_EQ(bent.path_jerk(0.5 * s1), J);
  Segment none;
  EXPECT_FALSE(plain.bend(z_end, 1.0, none));
  EXPECT_FALSE(Segment::start(z_end, h, 0.0).bend(z_end, 2.5, none));  // no jerk phase to take on
  EXPECT_FALSE(bent.bend(z_end, 2.5, none));                           // bent once
}

// The rest of a braking stop from a point of its cubic on is the same motion: the same states and
// the same time to rest; a point inside its final jerk phase, or a smooth stop, has no such tail.
TEST(Segment, ABrakingStopsTailIsTheSameMotion) {
  const double J = 600, a = 12, v0 = 2.5;
  const double tb = a / J, v1 = 0.5 * J * tb * tb, sigma_b = J * tb * tb * tb / 6;
  const double h = (v0 * v0 - v1 * v1) / (2 * a) + sigma_b;
  Segment st;
  ASSERT_TRUE(Segment::stop({v0 * v0, -2 * a, 0.0}, h, st, J));
  for (const double f : {0.2, 0.5, 0.9}) {
    const double s0 = f * st.junction();
    const Segment tail = st.braking_tail(s0);
    EXPECT_NEAR(tail.length(), h - s0, 1e-15);
    EXPECT_NEAR(tail.junction(), st.junction() - s0, 1e-15);
    EXPECT_NEAR(tail.duration(), st.duration() - st.time_to(s0), 1e-9) << f;
    for (const double x : {0.0, 0.3, 0.7, 1.0}) {
      const double sigma = x * tail.length();
      EXPECT_NEAR(tail.at(sigma).z, st.at(s0 + sigma).z, 1e-12) << f << " " << x;
      EXPECT_NEAR(tail.at(sigma).dz, st.at(s0 + sigma).dz, 1e-9) << f << " " << x;
    }
  }
}

// With a final jerk far above what the segment needs (a study's jerk limits × 1000), the braking
// stop's last jerk phase is shorter than σ's rounding (σ₁ = h): its path jerk at rest is the
// cubic's limit there, finite (trajectory.csv's last row took it as ∞ · 0 = NaN).
TEST(Segment, ABrakingStopWhoseJerkPhaseVanishesEndsWithAFinitePathJerk) {
  const double J = 1e12, a = 12, v0 = 2.5, h = v0 * v0 / (2 * a);
  Segment st;
  ASSERT_TRUE(Segment::stop({v0 * v0, -2 * a, 0.0}, h, st, J));
  ASSERT_EQ(st.junction(), h);
  EXPECT_TRUE(std::isfinite(st.path_jerk(h)));
  EXPECT_NEAR(st.path_jerk(h), 0.0, 1e-3);            // z'' finite, z = 0 at rest
  EXPECT_NEAR(st.duration(), v0 / a, 1e-4 * v0 / a);  // constant deceleration, within the scan of its t_b
}

}  // namespace
}  // namespace cograsp::planner
