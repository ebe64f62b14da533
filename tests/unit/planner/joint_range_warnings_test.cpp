// What `cograsp plan` warns of before it plans a joint-space path (joint_check_report.hpp): every
// joint that the path takes out of its range, with where it goes and where it first leaves; nothing
// for a path that stays inside.
#include <gtest/gtest.h>

#include "planner_host/planner/joint_check_report.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "tests/support/robots.hpp"

namespace cograsp::planner {
namespace {

std::vector<std::string> warnings_of(const std::string& file) {
  return joint_range_warnings(joint_check_report(scenario::load_joint_scenario(test::source_path(file))));
}

TEST(JointRangeWarnings, ASplineThatLeavesARangeIsNamed) {
  const std::vector<std::string> w = warnings_of("tests/data/robustness/spline_leaves_range.yaml");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("joint_2 goes 0.175 .. 2.949 rad, beyond its limits -1.657 .. 2.355, first at s = 0.297"),
            std::string::npos)
      << w[0];
}

TEST(JointRangeWarnings, APathInsideItsRangesGivesNone) {
  EXPECT_TRUE(warnings_of("examples/joint_line.yaml").empty());
}

}  // namespace
}  // namespace cograsp::planner
