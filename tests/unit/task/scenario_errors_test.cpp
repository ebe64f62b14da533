// Bad scenarios: every error names the file, the line and the key (or the robot, joint and s).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "planner_host/io/input_error.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/task_model.hpp"
#include "tests/support/robots.hpp"
#include "tests/support/scratch.hpp"

namespace cograsp::scenario {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The paper scenario with one text replacement, written to a temporary file (robot files by absolute path).
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read(test::source_path("examples/paper_moderate.yaml"));
  const std::string robots = test::source_path("examples/robots/");
  for (std::size_t p; (p = text.find(" robots/")) != std::string::npos;) text.replace(p, 8, " " + robots);
  if (!from.empty()) {
    const std::size_t p = text.find(from);
    EXPECT_NE(p, std::string::npos) << "the scenario has no '" << from << "'";
    if (p != std::string::npos) text.replace(p, from.size(), to);
  }
  const std::string path = test::scratch_path("cograsp_scenario_" + name + ".yaml").string();
  std::ofstream(path) << text;
  return path;
}

// Loading (and walking the path) fails with a message that contains every fragment.
void expect_error(const std::string& file, std::initializer_list<std::string> fragments) {
  try {
    const Scenario s = load_scenario(file);
    const task::TaskModel m(s);
    FAIL() << "no error for " << file;
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file, 0), 0u) << what;  // starts with the file name
    for (const auto& f : fragments) EXPECT_TRUE(std::regex_search(what, std::regex(f))) << what << "\n  lacks: " << f;
  }
}

TEST(ScenarioErrors, TheShippedScenariosLoad) {
  EXPECT_NO_THROW(load_scenario(test::source_path("examples/paper_moderate.yaml")));
  EXPECT_NO_THROW(load_scenario(test::source_path("examples/paper_fast.yaml")));
  EXPECT_NO_THROW(load_scenario(variant("unchanged", "", "")));
}

// grasp_control: the law by name or a map of it and its settings; the default is the regulation.
TEST(ScenarioErrors, GraspControlLawAndSettings) {
  EXPECT_EQ(load_scenario(variant("law_default", "", "")).grasp_control.law, GraspControlLaw::regulated);
  EXPECT_EQ(load_scenario(variant("law_paper", "admittance:", "grasp_control: paper\nadmittance:")).grasp_control.law,
            GraspControlLaw::paper);
  const Scenario s = load_scenario(variant(
      "law_map",
      "admittance:", "grasp_control: {law: regulated, bandwidth_hz: 3, correction_limit_m: 0.01}\nadmittance:"));
  EXPECT_EQ(s.grasp_control.law, GraspControlLaw::regulated);
  EXPECT_EQ(s.grasp_control.bandwidth_hz, 3.0);
  EXPECT_EQ(s.grasp_control.correction_limit_m, 0.01);
  EXPECT_EQ(s.grasp_control.rate_limit_m_s, GraspControlSettings{}.rate_limit_m_s);
  expect_error(variant("law_unknown", "admittance:", "grasp_control: careful\nadmittance:"),
               {R"(:\d+: grasp_control: unknown grasp-control law 'careful' \(expected paper or regulated\))"});
  expect_error(variant("law_key", "admittance:", "grasp_control: {law: paper, gain: 2}\nadmittance:"),
               {R"(grasp_control\.gain: unknown key)"});
  expect_error(variant("law_negative", "admittance:", "grasp_control: {bandwidth_hz: -1}\nadmittance:"),
               {R"(grasp_control\.bandwidth_hz: .*> 0)"});
}

// admittance.k_M: the paper's one factor for every axis, or one per contact-frame axis.
TEST(ScenarioErrors, AdmittanceMassFactorForEveryAxisOrPerAxis) {
  const Scenario one = load_scenario(variant("k_M_one", "  k_M: 1", "  k_M: 0.8"));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(one.admittance.k_M[i], 0.8);
  const Scenario six = load_scenario(variant("k_M_six", "  k_M: 1", "  k_M: [0.6, 1, 1, 1, 1, 2]"));
  EXPECT_EQ(six.admittance.k_M[0], 0.6);
  EXPECT_EQ(six.admittance.k_M[1], 1.0);
  EXPECT_EQ(six.admittance.k_M[5], 2.0);
  expect_error(variant("k_M_five", "  k_M: 1", "  k_M: [0.6, 1, 1, 1, 1]"),
               {R"(admittance\.k_M: expected a list of 6 numbers)"});
  expect_error(variant("k_M_zero", "  k_M: 1", "  k_M: [0.6, 0, 1, 1, 1, 1]"),
               {R"(admittance\.k_M\[1\]: must be > 0)"});
  expect_error(variant("k_M_negative", "  k_M: 1", "  k_M: -1"), {R"(admittance\.k_M: .*> 0)"});
}

// `admittance: auto` leaves the paper's values as the base the planner's choice starts from; any
// other word is refused naming it.
TEST(ScenarioErrors, AdmittanceAutoOrAMap) {
  const std::string paper = "admittance:                                     # [paper] k_M = 1, ξ_i = 4, K_E\n  k_M: 1";
  const std::string values = "\n  xi: [4, 4, 4, 4, 4, 4]\n  K_E: [10000, 8000, 8000, 500, 500, 500]";
  EXPECT_FALSE(load_scenario(variant("admittance_map", "", "")).admittance.automatic);
  const Scenario chosen = load_scenario(variant("admittance_auto", paper + values, "admittance: auto"));
  EXPECT_TRUE(chosen.admittance.automatic);
  EXPECT_EQ(chosen.admittance.k_M[0], 1.0);
  EXPECT_EQ(chosen.admittance.xi[0], 4.0);
  expect_error(variant("admittance_word", paper + values, "admittance: fast"),
               {R"(admittance: expected auto or a map of k_M, xi and K_E, got fast)"});
}

TEST(ScenarioErrors, SilPlant) {
  EXPECT_EQ(load_scenario(variant("plant_default", "", "")).sil.plant, PlantModel::realistic);
  EXPECT_EQ(load_scenario(variant("plant_ideal", "admittance:", "sil: {plant: ideal}\nadmittance:")).sil.plant,
            PlantModel::ideal);
  expect_error(variant("plant_unknown", "admittance:", "sil: {plant: rigid}\nadmittance:"),
               {R"(sil\.plant: unknown plant 'rigid' \(expected ideal or realistic\))"});
}

TEST(ScenarioErrors, UnknownKey) {
  expect_error(variant("unknown", "  mass_kg: 1.6", "  mass_kg: 1.6\n  colour: red"),
               {R"(:\d+: object\.colour: unknown key)"});
}

TEST(ScenarioErrors, MissingField) {
  expect_error(variant("missing", "  mass_kg: 1.6", ""), {R"(:\d+: object\.mass_kg: missing)"});
}

TEST(ScenarioErrors, WrongType) {
  expect_error(variant("type", "mass_kg: 1.6", "mass_kg: heavy"),
               {R"(:\d+: object\.mass_kg: expected a number, got 'heavy')"});
  expect_error(variant("list", "N_s: 102", "N_s: [1, 2]"), {R"(planner\.N_s: expected an integer)"});
}

TEST(ScenarioErrors, NonPhysicalValues) {
  expect_error(variant("mass", "mass_kg: 1.6", "mass_kg: -1.6"), {R"(object\.mass_kg: must be > 0, got -1.6)"});
  expect_error(variant("inertia", "[0.006, 0.002, 0.004]", "[0.006, 0.001, 0.004]"),
               {R"(:\d+: object\.inertia_kg_m2: not a physical inertia)"});
  expect_error(variant("mu", "friction: {friction_angle_deg: 28, safety_factor: 0.9}", "friction: {coefficient: 0}"),
               {R"(contact\.friction\.coefficient: must be > 0)"});
  expect_error(variant("fn", "{min: 80, max: 120}", "{min: 120, max: 80}"),
               {R"(:\d+: contact\.normal_force_N: min must be below max)"});
  expect_error(variant("power", "{min: -2000, max: 1200}", "{min: 100, max: 1200}"),
               {R"(power_W: expected min < 0 < max)"});
}

TEST(ScenarioErrors, WaypointOutOfReach) {
  // The first waypoint 1.4 m up: beyond both robots' reach.
  expect_error(variant("reach", "{xyz_m: [0.0, 0.00, 0.50], rpy_deg: [0, 0, 0]}",
                       "{xyz_m: [0.0, 0.00, 1.40], rpy_deg: [0, 0, 0]}"),
               {R"(path: robot 'left': the contact pose at s = 0 is out of reach from initial_q)"});
}

TEST(ScenarioErrors, SingularConfiguration) {
  // A strict limit on the condition number makes the start configuration count as singular.
  expect_error(
      variant("singular", "condition_limit: 100", "condition_limit: 5"),
      {R"(robot 'left': singular configuration at s = 0 \(condition number of J [0-9.]+ > planner\.condition_limit 5\))"});
}

TEST(ScenarioErrors, JointLimitCrossed) {
  // A copy of the Racer 3 whose first joint may turn by ±0.1 rad only: the carry needs more.
  std::string urdf = read(test::source_path("examples/robots/racer3.urdf"));
  urdf.replace(urdf.find(R"(lower="-2.966" upper="2.966")"), 28, R"(lower="-0.1" upper="0.1")");
  const std::string narrow = test::scratch_path("cograsp_racer3_narrow.urdf").string();
  std::ofstream(narrow) << urdf;
  expect_error(
      variant("limit", test::source_path("examples/robots/") + "racer3.urdf\n    drives", narrow + "\n    drives"),
      {R"(robot 'left': joint_1 leaves its range \[-0\.1, 0\.1\] rad at s = [0-9.]+)"});
}

}  // namespace
}  // namespace cograsp::scenario
