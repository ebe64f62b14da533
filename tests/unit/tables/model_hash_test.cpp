// What a table's hashes catch, each change on its own: the moderate paper plan's table against the
// controller configured from an edited scenario. The model hash covers every parameter of the
// robots as the controller holds them (chain, drives, tool, gravity in the base frame), so a drive
// file value, the tool pose, a turned base, a URDF inertia and gravity each make the controller
// refuse the table; a base moved without turning changes none of them, and what catches it (and any
// other edit of the scenario) is the scenario hash that `cograsp table verify --plan` checks.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "firmware/control/fixed_controller.hpp"
#include "planner_host/control/controller_setup.hpp"
#include "planner_host/io/files.hpp"
#include "tables/compiler/table_compiler.hpp"
#include "tests/support/scenario_edit.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::tables {
namespace {

const std::string kScenario = "examples/paper_moderate.yaml";

class ModelHash : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* d = std::getenv("COGRASP_PLAN_DIR");
    if (!d) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
    plan_dir_ = d;
    table_ = io::read_bytes(plan_dir_ + "/table.bin");
  }

  // The controller's verdict on the plan's table when configured from `scenario_file`.
  TableError controller_verdict(const std::string& scenario_file) const {
    const planner::PlanScenario scenario(scenario_file);
    const auto config = control_setup::fixed_config(control_setup::double_config(scenario));
    TableView view;
    return control::open_table(config, table_.data(), table_.size(), view);
  }

  std::string plan_dir_;
  std::vector<std::uint8_t> table_;
};

TEST_F(ModelHash, TheScenarioTheTableWasMadeForIsAccepted) {
  EXPECT_EQ(controller_verdict(test::source_path(kScenario)), TableError::ok);
  // The same robots from a copy of the scenario with other (non-robot) text: still the same model.
  EXPECT_EQ(controller_verdict(
                test::edited_scenario(kScenario, "hash_same", {{"scenario: paper_moderate", "scenario: copy"}})),
            TableError::ok);
}

TEST_F(ModelHash, CatchesADriveFileValue) {
  const std::string drives =
      test::edited_file("examples/robots/racer3.drives.yaml", "cograsp_racer3_edited.drives.yaml",
                        {{"rotor_inertia_kg_m2: 1.5e-5", "rotor_inertia_kg_m2: 1.6e-5"}});
  const std::string abs = test::source_path("examples/robots/racer3.drives.yaml");
  EXPECT_EQ(
      controller_verdict(test::edited_scenario(kScenario, "hash_drives", {{"drives: " + abs, "drives: " + drives}})),
      TableError::model_mismatch);
}

TEST_F(ModelHash, CatchesTheToolPose) {
  EXPECT_EQ(controller_verdict(test::edited_scenario(
                kScenario, "hash_tool", {{"tool_pose: {xyz_m: [0, 0, 0.06]", "tool_pose: {xyz_m: [0, 0, 0.061]"}})),
            TableError::model_mismatch);
}

TEST_F(ModelHash, CatchesATurnedBase) {
  EXPECT_EQ(controller_verdict(test::edited_scenario(kScenario, "hash_base_turned",
                                                     {{"base_pose: {xyz_m: [-0.55, 0.0, 0.0], rpy_deg: [0, 0, 0]}",
                                                       "base_pose: {xyz_m: [-0.55, 0.0, 0.0], rpy_deg: [1, 0, 0]}"}})),
            TableError::model_mismatch);
}

TEST_F(ModelHash, CatchesAUrdfInertia) {
  const std::string urdf = test::edited_file("examples/robots/racer3.urdf", "cograsp_hash_racer3.urdf",
                                             {{"ixx=\"0.031\" ixy=\"0.001\"", "ixx=\"0.032\" ixy=\"0.001\""}});
  const std::string abs = test::source_path("examples/robots/racer3.urdf");
  EXPECT_EQ(controller_verdict(test::edited_scenario(kScenario, "hash_urdf", {{"urdf: " + abs, "urdf: " + urdf}})),
            TableError::model_mismatch);
}

TEST_F(ModelHash, CatchesGravity) {
  EXPECT_EQ(controller_verdict(test::edited_scenario(
                kScenario, "hash_gravity",
                {{"scenario: paper_moderate", "scenario: paper_moderate\ngravity_m_s2: [0, 0, -9.80]"}})),
            TableError::model_mismatch);
}

// A base moved without turning: the robots' models in their own frames are the same, so the
// controller accepts the table; the scenario hash refuses it.
TEST_F(ModelHash, AMovedBaseIsCaughtByTheScenarioHashOnly) {
  const std::string moved =
      test::edited_scenario(kScenario, "hash_base_moved",
                            {{"base_pose: {xyz_m: [-0.55, 0.0, 0.0]", "base_pose: {xyz_m: [-0.551, 0.0, 0.0]"}});
  EXPECT_EQ(controller_verdict(moved), TableError::ok);

  const auto dir = test::scratch_path("cograsp_hash_moved_plan");
  std::filesystem::create_directories(dir);
  for (const char* f : {"trajectory.csv", "table.bin"})
    std::filesystem::copy_file(plan_dir_ + "/" + f, dir / f, std::filesystem::copy_options::overwrite_existing);
  nlohmann::json plan;
  std::ifstream(plan_dir_ + "/plan.json") >> plan;
  plan["scenario_file"] = moved;
  std::ofstream(dir / "plan.json") << plan.dump(2);

  const TableCheck refused = verify_table((dir / "table.bin").string(), dir.string(), Tolerances{});
  EXPECT_FALSE(refused.passed) << refused.report;
  EXPECT_NE(refused.report.find("changed since the table was made"), std::string::npos) << refused.report;
  const TableCheck accepted = verify_table(plan_dir_ + "/table.bin", plan_dir_, Tolerances{});
  EXPECT_TRUE(accepted.passed) << accepted.report;
}

}  // namespace
}  // namespace cograsp::tables
