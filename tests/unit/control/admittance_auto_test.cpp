// `admittance: auto` end to end on the host: the planner chooses the normal axis and records it in
// plan.json, the plan's scenario hands it to the controller's configuration (what the table compiler
// and the SIL bench build from), and a plan.json without it, or with a damaged one, is refused naming
// the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>

#include "planner_host/control/controller_setup.hpp"
#include "planner_host/io/input_error.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/planner/plan_dir.hpp"
#include "planner_host/planner/plan_task.hpp"

namespace cograsp {
namespace {

std::string read(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The fast paper scenario with `admittance: auto`, planned on a coarse grid into a fresh directory.
std::string auto_plan(const std::string& name) {
  const std::string dir = testing::TempDir() + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string text = read(COGRASP_SOURCE_DIR "/examples/paper_fast.yaml");
  text = std::regex_replace(text, std::regex("robots/"), COGRASP_SOURCE_DIR "/examples/robots/");
  text = std::regex_replace(text, std::regex("\nadmittance:[^\n]*\n(  [^\n]*\n)*"), "\nadmittance: auto\n");
  std::ofstream(dir + "/scenario.yaml") << text;
  auto task = planner::load_plan_task(dir + "/scenario.yaml");
  planner::PlanOptions o;
  o.N_s = 52, o.N_z = 510;
  planner::write_plan(dir + "/plan", *task, planner::make_plan(*task, o), o);
  return dir + "/plan";
}

TEST(AdmittanceAuto, ThePlanRecordsItsChoiceAndTheControllerUsesIt) {
  const std::string dir = auto_plan("admittance_auto");
  const planner::PlanDirectory plan = planner::read_plan_directory(dir);
  const nlohmann::json& a = plan.plan.at("admittance");
  EXPECT_EQ(a.at("chosen_by"), "planner");
  EXPECT_DOUBLE_EQ(a.at("k_M")[0].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(a.at("xi")[0].get<double>(), 4.0);
  EXPECT_GE(a.at("contact_loop").at("least_damped_moved_pole").at("damping_ratio").get<double>(), 0.06);

  const auto config = control_setup::double_config(planner::PlanScenario(plan));
  for (int r = 0; r < 2; ++r) {
    EXPECT_DOUBLE_EQ(config.robots[r].inverse_k_M_linear[0], 1 / 0.6);
    EXPECT_DOUBLE_EQ(config.robots[r].inverse_k_M_linear[1], 1.0);
  }
  // The scenario file alone does not know the choice: the paper's values.
  const auto unplanned = control_setup::double_config(planner::PlanScenario(plan.scenario_file()));
  EXPECT_DOUBLE_EQ(unplanned.robots[0].inverse_k_M_linear[0], 1.0);

  // The scenario's values where the scenario gives them: recorded as its own.
  auto paper = planner::load_plan_task(COGRASP_SOURCE_DIR "/examples/paper_fast.yaml");
  planner::PlanOptions o;
  o.N_s = 52, o.N_z = 510;
  const std::string paper_dir = testing::TempDir() + "/admittance_scenario";
  std::filesystem::remove_all(paper_dir);
  planner::write_plan(paper_dir, *paper, planner::make_plan(*paper, o), o);
  const nlohmann::json own = planner::read_plan_directory(paper_dir).plan.at("admittance");
  EXPECT_EQ(own.at("chosen_by"), "scenario");
  EXPECT_FALSE(own.contains("contact_loop"));
  EXPECT_DOUBLE_EQ(own.at("k_M")[0].get<double>(), 1.0);
}

TEST(AdmittanceAuto, APlanWithoutItsChoiceIsRefusedNamingTheField) {
  const std::string dir = auto_plan("admittance_auto_damaged");
  const auto refusal = [&](const std::function<void(nlohmann::json&)>& damage) {
    planner::PlanDirectory plan = planner::read_plan_directory(dir);
    damage(plan.plan);
    try {
      planner::PlanScenario scenario(plan);
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal([](nlohmann::json&) {}), "accepted");
  EXPECT_NE(refusal([](nlohmann::json& p) { p.erase("admittance"); }).find("plan.json: admittance: missing"),
            std::string::npos);
  EXPECT_NE(refusal([](nlohmann::json& p) { p["admittance"]["k_M"][0] = -1; }).find("admittance.k_M: must be 6 finite"),
            std::string::npos);
  EXPECT_NE(refusal([](nlohmann::json& p) { p["admittance"]["xi"].erase(5); }).find("admittance.xi: must be 6 numbers"),
            std::string::npos);
}

}  // namespace
}  // namespace cograsp
