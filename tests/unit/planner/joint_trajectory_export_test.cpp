// trajectory.json (ROS trajectory_msgs/JointTrajectory, one per robot) read back against
// trajectory.csv: the same positions, velocities, accelerations, efforts and times, for one robot
// and for two.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_dir.hpp"

namespace cograsp::planner {
namespace {

void expect_round_trip(const std::string& scenario, const std::string& dir, int robots) {
  auto task = load_plan_task(scenario);
  PlanOptions o;
  o.N_s = 22, o.N_z = 110, o.N_ch = 5;
  o.export_joint_trajectory = true;
  const PlanResult r = make_plan(*task, o);
  write_plan(dir, *task, r, o);
  std::ifstream in(dir + "/trajectory.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const Trajectory csv = read_trajectory(dir + "/trajectory.csv");
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(static_cast<int>(j.size()), robots);
  for (int rb = 0; rb < robots; ++rb) {
    const nlohmann::json& m = j[rb];
    EXPECT_EQ(m["header"]["frame_id"], task->robot(rb).robot.base_link);
    ASSERT_EQ(m["joint_names"].size(), 6u);
    EXPECT_EQ(m["joint_names"][0], task->robot(rb).robot.joints[0].name);
    ASSERT_EQ(m["points"].size(), csv.samples());
    const std::string p = std::string("r").append(std::to_string(rb + 1)).append("_");
    for (std::size_t i = 0; i < csv.samples(); ++i) {
      const nlohmann::json& pt = m["points"][i];
      const double t =
          pt["time_from_start"]["sec"].get<double>() + pt["time_from_start"]["nanosec"].get<double>() * 1e-9;
      EXPECT_NEAR(t, csv.rows[i][0], 1e-9);
      ASSERT_LT(pt["time_from_start"]["nanosec"].get<long long>(), 1000000000LL);
      for (int jn = 0; jn < 6; ++jn) {
        const auto col = [&](const char* what) {
          return csv.column_index(std::string(p).append(what).append(std::to_string(jn + 1)));
        };
        EXPECT_NEAR(pt["positions"][jn].get<double>(), csv.rows[i][col("q")], 1e-9);
        EXPECT_NEAR(pt["velocities"][jn].get<double>(), csv.rows[i][col("qd")], 1e-9);
        EXPECT_NEAR(pt["accelerations"][jn].get<double>(), csv.rows[i][col("qdd")], 1e-9);
        EXPECT_NEAR(pt["effort"][jn].get<double>(), csv.rows[i][col("tau")], 1e-9);
      }
    }
  }
}

TEST(TrajectoryColumns, AreWhereTheHeaderNamesThem) {
  for (const TrajectoryLayout l : {TrajectoryLayout{1, 6, false}, TrajectoryLayout{2, 6, true},
                                   TrajectoryLayout{1, 7, false}, TrajectoryLayout{1, 1, false}}) {
    const int robots = l.robots;
    const std::vector<std::string> h = l.header();
    const char* quantity[] = {"q", "qd", "qdd", "qddd", "tau"};
    for (int r = 0; r < robots; ++r)
      for (int q = 0; q < 5; ++q)
        for (int j = 0; j < l.joints; ++j)
          EXPECT_EQ(h[l.joint_column(r, q, j)], std::string("r")
                                                    .append(std::to_string(r + 1))
                                                    .append("_")
                                                    .append(quantity[q])
                                                    .append(std::to_string(j + 1)));
    EXPECT_EQ(h[l.power_column()], "power");
    if (l.contacts) {
      EXPECT_EQ(h[l.contact_column(1, 0)], "r2_fN");
      EXPECT_EQ(h[l.contact_column(0, 1)], "r1_fT");
      EXPECT_EQ(h.size(), l.contact_column(1, 1) + 1);
    } else {
      EXPECT_EQ(h.size(), l.power_column() + 1);
    }
    // The reader finds the layout from the header, and names the first wrong column of one broken.
    const TrajectoryLayout back = TrajectoryLayout::of_header("trajectory.csv", h);
    EXPECT_EQ(back.robots, l.robots);
    EXPECT_EQ(back.joints, l.joints);
    EXPECT_EQ(back.contacts, l.contacts);
    std::vector<std::string> broken = h;
    broken.erase(broken.begin() + static_cast<long>(l.joint_column(0, 1, 0)));  // r1_qd1 missing
    try {
      (void)TrajectoryLayout::of_header("trajectory.csv", broken);
      ADD_FAILURE() << "a header without r1_qd1 was read";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("where 'r1_qd1' was expected"), std::string::npos) << e.what();
    }
  }
}

TEST(JointTrajectoryExport, OneRobotRoundTripsToTheCsv) {
  const std::string dir = testing::TempDir() + "/export_joint_line";
  expect_round_trip(COGRASP_SOURCE_DIR "/examples/joint_line.yaml", dir, 1);
}

TEST(JointTrajectoryExport, TwoRobotsOneMessageEach) {
  const std::string dir = testing::TempDir() + "/export_paper";
  expect_round_trip(COGRASP_SOURCE_DIR "/examples/paper_moderate.yaml", dir, 2);
}

TEST(JointTrajectoryExport, NotWrittenUnlessAsked) {
  const std::string dir = testing::TempDir() + "/export_none";
  std::filesystem::remove_all(dir);
  auto task = load_plan_task(COGRASP_SOURCE_DIR "/examples/joint_line.yaml");
  PlanOptions o;
  o.N_s = 22, o.N_z = 110, o.N_ch = 5;
  write_plan(dir, *task, make_plan(*task, o), o);
  EXPECT_TRUE(std::filesystem::exists(dir + "/trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/trajectory.json"));
}

}  // namespace
}  // namespace cograsp::planner
