// The fit of a dense joint path: within its tolerance of every waypoint (measured here against the
// spline sampled densely, not by the fit's own measure), with few knots on a smooth path and more
// where the path turns; and the 2000-waypoint CSV example planned and verified.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "planner_host/planner/path_fit.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/verify.hpp"

namespace cograsp::planner {
namespace {

std::vector<scenario::JointValues> dense_path(int n, double wiggle, double rounding, int joints = 6) {
  std::vector<scenario::JointValues> w;
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    scenario::JointValues q(joints);
    for (int j = 0; j < joints; ++j) {
      q[j] = 0.1 * j + (1.0 + 0.1 * j) * u + 0.2 * std::sin(M_PI * u * (1 + 3 * wiggle)) * (j % 2 ? -1 : 1);
      q[j] = std::round(q[j] / rounding) * rounding;  // as a planner's file rounds them
    }
    w.push_back(q);
  }
  return w;
}

// The largest distance (max over joints, at the nearest of 20001 samples) of a waypoint from the spline.
double true_deviation(const std::vector<scenario::JointValues>& w, const PathFit& fit) {
  std::vector<scenario::JointValues> knots;
  for (std::size_t i : fit.kept) knots.push_back(w[i]);
  const JointSpline sp = spline_through(knots);
  std::vector<scenario::JointValues> samples;
  for (int k = 0; k <= 20000; ++k) samples.push_back(sp.at(k / 20000.0));
  double worst = 0;
  for (const auto& q : w) {
    double nearest = INFINITY;
    for (const auto& p : samples) {
      double d = 0;
      for (std::size_t j = 0; j < q.size(); ++j) d = std::max(d, std::abs(p[j] - q[j]));
      nearest = std::min(nearest, d);
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(PathFit, WithinItsToleranceOfEveryWaypointWithFewKnots) {
  const auto smooth = dense_path(2000, 0, 1e-7), turning = dense_path(2000, 1, 1e-7);
  for (double tol : {1e-3, 1e-4}) {
    const PathFit a = fit_path(smooth, tol), b = fit_path(turning, tol);
    EXPECT_LE(a.deviation_rad, tol);
    EXPECT_LE(b.deviation_rad, tol);
    EXPECT_LE(true_deviation(smooth, a), tol * (1 + 1e-9));
    EXPECT_LE(true_deviation(turning, b), tol * (1 + 1e-9));
    EXPECT_LT(a.kept.size(), 40u);
    EXPECT_GT(b.kept.size(), a.kept.size());  // a path that turns more needs more knots
    EXPECT_EQ(a.kept.front(), 0u);
    EXPECT_EQ(a.kept.back(), 1999u);
  }
  // A tolerance below the rounding keeps (nearly) every waypoint: the fit never claims what it has not.
  const PathFit tight = fit_path(smooth, 1e-12);
  EXPECT_GT(tight.kept.size(), 1000u);
}

// Every joint count from 1 to 7 (one, two or three splines of three coordinates): the spline passes
// through its knots in every joint, and its motion's derivatives are those of its positions.
TEST(PathFit, ASplineOfAnyJointCountPassesItsKnotsWithConsistentDerivatives) {
  for (int joints = 1; joints <= scenario::kMaxArmJoints; ++joints) {
    const auto w = dense_path(7, 1, 1e-12, joints);
    const JointSpline sp = spline_through(w);
    ASSERT_EQ(sp.joints, joints);
    for (std::size_t k = 0; k < w.size(); ++k) {
      const scenario::JointValues q = sp.at(sp.knots[k]);
      ASSERT_EQ(q.size(), static_cast<std::size_t>(joints));
      for (int j = 0; j < joints; ++j) EXPECT_NEAR(q[j], w[k][j], 1e-12) << joints << " joints, knot " << k;
    }
    const double s = 0.37, h = 1e-5;
    const JointMotion m = sp.motion(s);
    const scenario::JointValues a = sp.at(s - h), b = sp.at(s + h);
    for (int j = 0; j < joints; ++j) {
      EXPECT_EQ(m.q[j], sp.at(s)[j]);
      EXPECT_NEAR(m.dq[j], (b[j] - a[j]) / (2 * h), 1e-6 * (1 + std::abs(m.dq[j])));
    }
    for (int j = joints; j < robot::kMaxChainJoints; ++j) EXPECT_EQ(m.q[j], 0.0);  // unused entries
  }
}

TEST(PathFit, TheDenseCsvExamplePlansAndVerifies) {
  const std::string dir = testing::TempDir() + "/dense_csv";
  std::filesystem::remove_all(dir);
  auto task = load_plan_task(COGRASP_SOURCE_DIR "/examples/joint_path_from_csv.yaml");
  PlanOptions o;
  o.N_s = 52, o.N_z = 510;
  const PlanResult r = make_plan(*task, o);
  write_plan(dir, *task, r, o);
  const VerifyReport v = verify_plan(dir);
  EXPECT_TRUE(v.passed()) << format_verify_report(v);
  EXPECT_GT(v.worst, 0.99);  // time-optimal: some limit is reached
}

}  // namespace
}  // namespace cograsp::planner
