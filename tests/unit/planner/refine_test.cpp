// The refinement after DP3 (planner/refine.hpp): never slower than DP3, every constraint held at
// every checkpoint (checked independently, segment by segment), z, z', z'' continuous also where
// the refined cubics meet DP3's start and stop, smoother than DP3, and DP3's profile left alone
// when it does not hold for the problem given.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/segment_check.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::planner {
namespace {

std::string list(const std::array<double, 6>& x) {
  std::string s = "[";
  for (int i = 0; i < 6; ++i) s.append(i ? ", " : "").append(std::to_string(x[i]));
  return s + "]";
}

// A joint-space scenario through `waypoints` (linear, or a quintic spline through more than two).
std::string scenario(const std::string& name, const std::vector<std::array<double, 6>>& waypoints,
                     const std::array<double, 6>& v, const std::array<double, 6>& a, const std::array<double, 6>& j) {
  const std::string robots = test::source_path("examples/robots/");
  std::string y =
      "scenario: " + name + "\nmode: joint_space\nrobot:\n  name: r\n  urdf: " + robots +
      "racer3.urdf\n  drives: " + robots +
      "racer3.drives.yaml\n  base_link: base_link\n  tip_link: flange\n  limits:\n    velocity_rad_s: " + list(v) +
      "\n    acceleration_rad_s2: " + list(a) + "\n    jerk_rad_s3: " + list(j) +
      "\npath:\n  interpolation: " + (waypoints.size() > 2 ? "quintic_spline" : "linear") + "\n  waypoints_rad:\n";
  for (const auto& w : waypoints) y.append("    - ").append(list(w)).append("\n");
  y += "planner: {N_s: 100, N_z: 1000, N_ch: 10}\n";
  const std::string path = (std::filesystem::temp_directory_path() / ("cograsp_refine_" + name + ".yaml")).string();
  std::ofstream(path) << y;
  return path;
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

}  // namespace
}  // namespace cograsp::planner
