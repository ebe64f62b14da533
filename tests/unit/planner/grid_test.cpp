// The grid a plan is made on (plan.hpp, grid_used): what the options give, else the scenario's, and
// an N_s given alone takes N_z along; with that rule a finer grid gives a plan at least as good
// (issue 21: at most 0.2 % slower) on a torque-limited line without jerk limits (with N_z kept at
// 1000 the study's line was 0.24 % slower at N_s 200: docs/planner.md).
#include <gtest/gtest.h>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_task.hpp"
#include "tests/support/joint_space_scenario.hpp"

namespace cograsp::planner {
namespace {

TEST(Grid, AnNsGivenAloneTakesNzAlongInTheScenariosProportion) {
  scenario::PlannerSettings st;
  st.N_s = 102, st.N_z = 1020, st.N_ch = 10;
  PlanOptions o;
  GridUsed g = grid_used(st, o);
  EXPECT_EQ(g.N_s, 102);
  EXPECT_EQ(g.N_z, 1020);
  EXPECT_EQ(g.N_ch, 10);
  o.N_s = 204;
  g = grid_used(st, o);
  EXPECT_EQ(g.N_s, 204);
  EXPECT_EQ(g.N_z, 2040);
  o.N_z = 777;  // given: kept
  EXPECT_EQ(grid_used(st, o).N_z, 777);
  o.N_z = 0, o.N_s = 4;  // never below the smallest N_z the scenario format allows
  EXPECT_EQ(grid_used(st, o).N_z, 40);
  st.N_z = 2, o.N_s = 51;
  EXPECT_EQ(grid_used(st, o).N_z, scenario::kGrid.N_z_min);
}

// A racer3 line whose speed-dependent torque limits bind, jerk limits × 1000 (seed 1201 of the
// session 22 study): N_s 100 and 200.
TEST(Grid, AFinerGridWithNzAlongGivesATorqueLineAtLeastAsGood) {
  test::JointSpaceLimits lim;
  lim.velocity_rad_s = {1.96896, 1.36565, 2.07487, 1.56007, 3.20473, 3.10353};
  lim.acceleration_rad_s2 = {37.0795, 33.6796, 35.6308, 19.6751, 7.58863, 21.3591};
  lim.jerk_rad_s3 = {4000, 4000, 4000, 4000, 4000, 4000};
  lim.torque_N_m = {182.027, 147.808, 78.6616, 26.9873, 28.6033, 21.3371};
  lim.torque_speed_from_drives = true;
  const std::string file =
      test::joint_space_scenario("grid_torque_line",
                                 {{-0.56218, 0.35842, 0.0554226, -0.12263, 0.672302, -0.465807},
                                  {0.0821324, 0.0514119, -0.239947, 0.453619, -0.00743895, -0.298437}},
                                 lim);
  auto t_e = [&](int N_s, int N_z) {
    auto task = load_plan_task(file);
    PlanOptions o;
    o.N_s = N_s, o.N_z = N_z, o.jerk_scale = 1000;
    const PlanResult r = make_plan(*task, o);
    return r.profile.duration_s;
  };
  const double coarse = t_e(100, 0), fine = t_e(200, 0);
  std::printf("N_s 100: %.5f s, N_s 200 (N_z 2000): %.5f s\n", coarse, fine);
  EXPECT_LE(fine, coarse * 1.002);
}

}  // namespace
}  // namespace cograsp::planner
