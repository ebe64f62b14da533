// URDF loading: chains between named links, fixed joints folded in, limits, and clear errors.
// Tolerances: the expected values are exact sums of the file's numbers, so the bounds are rounding
// (1e-15 for a few additions, 1e-12 for torques of several products).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "planner_host/io/input_error.hpp"
#include "tests/support/chain_eval.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::test {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test::scratch_path("cograsp_test_" + name).string();
  std::ofstream(path) << text;
  return path;
}

// Expects load_urdf to throw an InputError whose message contains every fragment.
void expect_error(const std::string& file, const std::string& base, const std::string& tip,
                  std::initializer_list<std::string> fragments) {
  try {
    robot::load_urdf(file, base, tip);
    FAIL() << "no error for " << file;
  } catch (const io::InputError& e) {
    for (const auto& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " lacks " << f;
  }
}

// Two revolute joints about y with a fixed joint between them carrying a point mass; gravity -z.
const char* kFolded = R"(<robot name="folded">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.5 0 0"/><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="b"><inertial><origin xyz="0 0 0"/><mass value="3"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="c"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="fix" type="fixed"><origin xyz="1 0 0"/><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><origin xyz="0 0 0"/><parent link="b"/><child link="c"/><axis xyz="0 1 0"/></joint>
  <joint name="to_tip" type="fixed"><origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/><parent link="c"/><child link="tip"/></joint>
</robot>)";

TEST(UrdfLoading, FixedJointsFoldIntoNeighbours) {
  const std::string file = write_temp("folded.urdf", kFolded);
  const robot::RobotDescription r = robot::load_urdf(file, "base", "tip");
  ASSERT_EQ(r.joints.size(), 2u);
  EXPECT_EQ(r.joints[1].name, "j2");
  EXPECT_TRUE(std::isinf(r.joints[1].limits.upper_rad));  // continuous
  EXPECT_DOUBLE_EQ(r.joints[0].limits.velocity_rad_s, 2.0);
  const auto c = robot::make_chain<2>(r, robot::DriveModel::rigid_bodies);
  // The fixed link's 3 kg joins link a: 5 kg with the COM at (2*0.5 + 3*1)/5 = 0.8 m.
  EXPECT_DOUBLE_EQ(c.bodies[0].mass, 5.0);
  EXPECT_NEAR(c.bodies[0].com.x, 0.8, 1e-15);
  EXPECT_NEAR(c.joints[1].origin.x, 1.0, 1e-15);
  EXPECT_NEAR(c.tool.origin.x, 0.5, 1e-15);

  // Horizontal arm (q = 0): holding torques by hand. Joint axis y, arm along x, gravity -z: a
  // mass m at x needs τ_y = -m g x about y... with τ = axis·(r x F_hold), F_hold = +m g z.
  const double g = 9.81;
  model::JointVector<double, 2> tau{};
  model::rnea(c, model::RneaInput<Q, 2>{{0, 0}, {0, 0}, {0, 0}, {0, 0, -g}, {V3::zero(), V3::zero()}}, tau);
  EXPECT_NEAR(tau[0], -(2 * 0.5 + 3 * 1.0 + 1 * 1.25) * g, 1e-12);
  EXPECT_NEAR(tau[1], -(1 * 0.25) * g, 1e-12);
  // The tool is at x = 1.5 turned 90° about z.
  model::ChainKinematics<Q, 2> k{};
  model::forward_kinematics(c, {0.0, 0.0}, k);
  EXPECT_NEAR(k.tool.origin.x, 1.5, 1e-15);
  EXPECT_NEAR(k.tool.rotation.m[1][0], 1.0, 1e-15);
}

TEST(UrdfLoading, MissingFile) {
  expect_error("/nonexistent/robot.urdf", "a", "b", {"/nonexistent/robot.urdf", "cannot open"});
}

TEST(UrdfLoading, MalformedXml) {
  const std::string file = write_temp("malformed.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
  expect_error(file, "a", "a", {file, "not a valid URDF"});
}

TEST(UrdfLoading, UnknownLinks) {
  const std::string file = write_temp("folded2.urdf", kFolded);
  expect_error(file, "nope", "tip", {file, "<link name=\"nope\">", "base link not found"});
  expect_error(file, "base", "nope", {file, "<link name=\"nope\">", "tip link not found"});
}

TEST(UrdfLoading, LinksNotOnOneChain) {
  const std::string file = write_temp("folded3.urdf", kFolded);
  expect_error(file, "tip", "base", {file, "not below base link 'tip'"});
}

TEST(UrdfLoading, UnsupportedJointType) {
  std::string text = kFolded;
  text.replace(text.find("type=\"continuous\""), 17, "type=\"prismatic\"");
  text.replace(text.find("<axis xyz=\"0 1 0\"/></joint>\n  <joint name=\"to_tip\""), 27,
               "<axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>");
  const std::string file = write_temp("prismatic.urdf", text);
  expect_error(file, "base", "tip", {file, "<joint name=\"j2\">", "unsupported joint type 'prismatic'"});
}

TEST(UrdfLoading, ShippedRobotsHaveSixJointsAndTheirLimits) {
  const robot::RobotDescription r = racer3();
  ASSERT_EQ(r.joints.size(), 6u);
  EXPECT_DOUBLE_EQ(r.joints[0].limits.velocity_rad_s, 7.679);
  EXPECT_DOUBLE_EQ(r.joints[5].limits.upper_rad, 47.1);
  EXPECT_DOUBLE_EQ(r.joints[2].limits.effort_N_m, 74);
  EXPECT_EQ(puma560().joints.size(), 6u);
}

}  // namespace
}  // namespace cograsp::test
