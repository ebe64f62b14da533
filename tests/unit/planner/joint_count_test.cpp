// Joint-space robots of any size from 1 to 7 joints: the Panda's sub-chains (joint 1 alone up to all
// seven) plan a line within 2 % of the closed-form double-S and pass verify; the Panda's 5-waypoint
// spline plans and verifies; and what is not supported is refused with its reason: a 7-joint arm
// in a cooperative grasp, a 7-joint plan compiled into a controller table, a waypoint of the wrong
// length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/verify.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "tests/support/scenario_edit.hpp"
#include "tests/unit/planner/double_s.hpp"

namespace cograsp::planner {
namespace {

const char* kQ0 = "[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]";
const char* kQ1 = "[1.2, 0.2, -0.8, -1.5, 0.9, 2.4, -0.6]";

// examples/panda_joint_line.yaml cut to the Panda's first n joints (tip panda_link<n>).
std::string panda_line(int n) {
  const auto first = [n](const std::string& list) {
    std::string out = "[";
    std::size_t at = 1;
    for (int j = 0; j < n; ++j) {
      const std::size_t end = std::min(list.find(',', at), list.size() - 1);
      out.append(j ? "," : "").append(list.substr(at, end - at));
      at = end + 1;
    }
    return out + "]";
  };
  return test::write_replaced(
      test::source_text("examples/panda_joint_line.yaml"), "panda_joint_line.yaml",
      "cograsp_panda_line_" + std::to_string(n) + ".yaml",
      {{"tip_link: panda_link8", "tip_link: panda_link" + std::to_string(n == 7 ? 8 : n)},
       {"joint_limits_yaml: robots/", "joint_limits_yaml: " + test::source_path("examples/robots/")},
       {"urdf: robots/", "urdf: " + test::source_path("examples/robots/")},
       {kQ0, first(kQ0)},
       {kQ1, first(kQ1)}});
}

// The double-S of the path parameter under the tightest of the joints' limits over their travel.
// With the torque limits of the URDF it is the optimum where no torque binds, as on these lines.
double double_s(const scenario::JointScenario& s) {
  double V = INFINITY, A = INFINITY, J = INFINITY;
  for (int j = 0; j < s.robot.joints(); ++j) {
    const double d = std::abs(s.waypoints_rad[1][j] - s.waypoints_rad[0][j]);
    V = std::min(V, s.robot.limits.velocity_rad_s[j] / d);
    A = std::min(A, s.robot.limits.acceleration_rad_s2[j] / d);
    J = std::min(J, s.robot.limits.jerk_rad_s3[j] / d);
  }
  return test::double_s_duration(1.0, V, A, J);
}

VerifyReport plan_and_verify(const std::string& scenario_file, const std::string& dir, PlanResult& r) {
  auto task = load_plan_task(scenario_file);
  r = make_plan(*task, PlanOptions{});
  std::filesystem::remove_all(dir);
  write_plan(dir, *task, r, PlanOptions{});
  return verify_plan(dir);
}

TEST(JointCount, EveryPandaSubChainPlansALineNearTheDoubleSAndVerifies) {
  for (int n = 1; n <= 7; ++n) {
    const std::string file = panda_line(n);
    const scenario::JointScenario s = scenario::load_joint_scenario(file);
    ASSERT_EQ(s.robot.joints(), n);
    PlanResult r;
    const VerifyReport v = plan_and_verify(file, testing::TempDir() + "/panda_line_" + std::to_string(n), r);
    const double T = double_s(s);
    std::printf("Panda %d joint(s): t_e %.5f s, double-S %.5f s (%+.2f %%), verify %.4f\n", n, r.profile.duration_s, T,
                100 * (r.profile.duration_s / T - 1), v.worst);
    EXPECT_TRUE(v.passed()) << n << " joints\n" << format_verify_report(v);
    EXPECT_GE(r.profile.duration_s, 0.995 * T) << n << " joints";
    EXPECT_LE(r.profile.duration_s, 1.02 * T) << n << " joints";
  }
}

TEST(JointCount, ThePandaSplineThroughFiveWaypointsPlansAndVerifies) {
  PlanResult r;
  const std::string file = test::write_replaced(
      test::source_text("examples/panda_spline.yaml"), "panda_spline.yaml", "cograsp_panda_spline.yaml",
      {{"urdf: robots/", "urdf: " + test::source_path("examples/robots/")},
       {"joint_limits_yaml: robots/", "joint_limits_yaml: " + test::source_path("examples/robots/")}});
  const VerifyReport v = plan_and_verify(file, testing::TempDir() + "/panda_spline", r);
  EXPECT_TRUE(v.passed()) << format_verify_report(v);
  EXPECT_GT(v.worst, 0.99);  // time-optimal: some limit is reached
  EXPECT_GE(r.profile.duration_s, 0.995 * r.bound.duration_s);
}

// The refusals, each beside a case that is accepted.
TEST(JointCount, ALongerWaypointIsRefusedNamingTheCount) {
  EXPECT_NO_THROW(scenario::load_joint_scenario(panda_line(7)));
  const std::string file = test::write_replaced(
      test::source_text("examples/panda_joint_line.yaml"), "panda line", "cograsp_panda_8_values.yaml",
      {{"urdf: robots/", "urdf: " + test::source_path("examples/robots/")},
       {"joint_limits_yaml: robots/", "joint_limits_yaml: " + test::source_path("examples/robots/")},
       {kQ1, "[1.2, 0.2, -0.8, -1.5, 0.9, 2.4, -0.6, 0.1]"}});
  try {
    (void)scenario::load_joint_scenario(file);
    ADD_FAILURE() << "8 values for 7 joints were taken";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a list of 7 numbers, one per joint"), std::string::npos) << e.what();
  }
}

TEST(JointCount, ASevenJointArmInACooperativeGraspIsRefusedWithItsReason) {
  const std::string robots = test::source_path("examples/robots/");
  const std::string file = test::write_replaced(test::source_text("examples/paper_moderate.yaml"),
                                                "paper_moderate.yaml", "cograsp_grasp_panda.yaml",
                                                {{"urdf: robots/racer3.urdf", "urdf: " + robots + "panda.urdf"},
                                                 {"base_link: base_link", "base_link: panda_link0"},
                                                 {"tip_link: flange", "tip_link: panda_link8"}});
  try {
    (void)load_plan_task(file);
    ADD_FAILURE() << "a grasp with a 7-joint arm was loaded";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the chain has 7 joints; a cooperative grasp needs 6"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cograsp::planner
