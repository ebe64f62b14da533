// Drive files: values referred to the joint side, the torque-speed characteristic, and clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planner_host/io/input_error.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::test {
namespace {

const std::string kUrdf = source_path("examples/robots/puma560.urdf");

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test::scratch_path("cograsp_test_" + name).string();
  std::ofstream(path) << text;
  return path;
}

std::string drive_file_with(const std::string& joint1) {
  std::string text = "robot: puma560\njoints:\n  joint_1: " + joint1 + "\n";
  for (int j = 2; j <= 6; ++j)
    text += "  joint_" + std::to_string(j) +
            ": {gear_ratio: 50, rotor_inertia_kg_m2: 1.0e-4, viscous_friction_N_m_s_per_rad: 1.0e-3, "
            "coulomb_friction_N_m: [0.1, -0.1]}\n";
  return text;
}

void expect_error(const std::string& name, const std::string& text, std::initializer_list<std::string> fragments) {
  const std::string file = write_temp(name, text);
  try {
    robot::load_robot(kUrdf, "base_link", "flange", file);
    FAIL() << "no error for " << text;
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    for (const auto& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " lacks " << f;
  }
}

const std::string kGood =
    "{gear_ratio: -62.6111, rotor_inertia_kg_m2: 200.0e-6, viscous_friction_N_m_s_per_rad: 1.48e-3, "
    "coulomb_friction_N_m: [0.395, -0.435], "
    "torque_speed_curve: [[0, 100], [2, 100], [4, 50]]}";

TEST(DriveFile, TorqueSpeedCurveIsInterpolatedAndHeldBeyondItsEnd) {
  const std::string file = write_temp("good.drives.yaml", drive_file_with(kGood));
  const robot::RobotDescription r = robot::load_robot(kUrdf, "base_link", "flange", file);
  const auto& j = r.joints[0];
  EXPECT_DOUBLE_EQ(robot::torque_limit(j, 0.0), 100);
  EXPECT_DOUBLE_EQ(robot::torque_limit(j, -1.5), 100);
  EXPECT_DOUBLE_EQ(robot::torque_limit(j, 3.0), 75);
  EXPECT_DOUBLE_EQ(robot::torque_limit(j, -3.5), 62.5);
  EXPECT_DOUBLE_EQ(robot::torque_limit(j, 9.0), 50);
  EXPECT_DOUBLE_EQ(robot::torque_limit(r.joints[1], 9.0), 100);  // no curve: URDF effort
}

TEST(DriveFile, MissingFile) {
  try {
    robot::load_robot(kUrdf, "base_link", "flange", "/nonexistent/x.drives.yaml");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.drives.yaml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(DriveFile, MissingJoint) {
  expect_error("missing_joint.yaml", "robot: puma560\njoints:\n  joint_1: " + kGood + "\n",
               {"joints", "no drive for joint 'joint_2' of", "puma560.urdf"});
}

TEST(DriveFile, MissingValue) {
  expect_error("missing_value.yaml",
               drive_file_with("{gear_ratio: 10, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0]}"),
               {":3:", "joints.joint_1.rotor_inertia_kg_m2", "missing"});
}

TEST(DriveFile, NonPositiveValues) {
  expect_error(
      "zero_inertia.yaml",
      drive_file_with(
          "{gear_ratio: 10, rotor_inertia_kg_m2: 0, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0]}"),
      {"joints.joint_1.rotor_inertia_kg_m2", "must be > 0"});
  expect_error("zero_gear.yaml",
               drive_file_with("{gear_ratio: 0, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, "
                               "coulomb_friction_N_m: [0, 0]}"),
               {"joints.joint_1.gear_ratio", "non-zero"});
  expect_error("negative_viscous.yaml",
               drive_file_with("{gear_ratio: 1, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: -1, "
                               "coulomb_friction_N_m: [0, 0]}"),
               {"joints.joint_1.viscous_friction_N_m_s_per_rad", "must be >= 0"});
  expect_error(
      "bad_curve.yaml",
      drive_file_with(
          "{gear_ratio: 1, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0], "
          "torque_speed_curve: [[0, 10], [1, -5]]}"),
      {"joints.joint_1.torque_speed_curve[1]", "torque_N_m > 0"});
}

// The realistic SIL plant's keys: read where given (the rest stay 0, "not given"), refused when
// not physical.
TEST(DriveFile, TorqueLoopAndGearElasticity) {
  const std::string with =
      "{gear_ratio: 10, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0], "
      "torque_bandwidth_hz: 650, gear_stiffness_N_m_per_rad: 2.5e4, gear_damping_N_m_s_per_rad: 3}";
  const robot::RobotDescription r =
      robot::load_robot(kUrdf, "base_link", "flange", write_temp("gears.yaml", drive_file_with(with)));
  EXPECT_EQ(r.joints[0].drive.torque_bandwidth_hz, 650.0);
  EXPECT_EQ(r.joints[0].drive.gear_stiffness_N_m_per_rad, 2.5e4);
  EXPECT_EQ(r.joints[0].drive.gear_damping_N_m_s_per_rad, 3.0);
  EXPECT_EQ(r.joints[1].drive.gear_stiffness_N_m_per_rad, 0.0);
  const std::string base =
      "{gear_ratio: 10, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0], ";
  expect_error("zero_stiffness.yaml", drive_file_with(base + "gear_stiffness_N_m_per_rad: 0}"),
               {"joints.joint_1.gear_stiffness_N_m_per_rad", "must be > 0"});
  expect_error("negative_damping.yaml", drive_file_with(base + "gear_damping_N_m_s_per_rad: -1}"),
               {"joints.joint_1.gear_damping_N_m_s_per_rad", "must be >= 0"});
  expect_error("zero_bandwidth.yaml", drive_file_with(base + "torque_bandwidth_hz: 0}"),
               {"joints.joint_1.torque_bandwidth_hz", "must be > 0"});
}

TEST(DriveFile, WrongTypesAndUnknownKeys) {
  expect_error("wrong_type.yaml",
               drive_file_with("{gear_ratio: fast, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, "
                               "coulomb_friction_N_m: [0, 0]}"),
               {"joints.joint_1.gear_ratio", "expected a number, got 'fast'"});
  expect_error(
      "unknown_key.yaml",
      drive_file_with(
          "{gear_ratio: 1, rotor_inertia_kg_m2: 1e-4, viscous_friction_N_m_s_per_rad: 0, coulomb_friction_N_m: [0, 0], "
          "efficiency: 0.9}"),
      {"joints.joint_1.efficiency", "unknown key"});
  expect_error("other_robot.yaml", "robot: racer3\njoints: {}\n", {"robot", "for robot 'racer3'"});
  expect_error("not_yaml.yaml", "joints: [unclosed\n", {"not valid YAML"});
}

// A robot's drive file serves a shorter chain of its joints (the drives of the joints beyond it are
// not read); a key that is no joint of the URDF at all is still refused.
TEST(DriveFile, ServesAShorterChainAndRefusesAJointTheUrdfLacks) {
  const std::string file = write_temp("full.yaml", drive_file_with(kGood));
  const robot::RobotDescription wrist = robot::load_robot(kUrdf, "base_link", "link_3", file);
  ASSERT_EQ(wrist.joints.size(), 3u);
  EXPECT_DOUBLE_EQ(wrist.joints[0].drive.gear_ratio, -62.6111);
  EXPECT_DOUBLE_EQ(wrist.joints[2].drive.gear_ratio, 50);
  expect_error("typo.yaml", drive_file_with(kGood) + "  joint_7: " + kGood + "\n",
               {"joints.joint_7", "no such joint in", "puma560.urdf"});
}

}  // namespace
}  // namespace cograsp::test
