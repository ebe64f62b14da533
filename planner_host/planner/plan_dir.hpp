// A plan directory as `cograsp plan` wrote it, read back for the tools that take one (`verify`,
// `table compile`, `sil`): plan.json, trajectory.csv and the scenario the plan was made for, with
// its robots. Errors name the file, the line and the column.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner_host/robot/any_chain.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/robot_kinematics.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

// The columns of trajectory.csv: t, s, ṡ, s̈; per robot q, q̇, q̈, q⃛ and τ of each of its joints;
// the power; per contact f_N and f_T.
struct TrajectoryLayout {
  int robots = 1;
  int joints = 6;  // per robot
  bool contacts = false;

  std::vector<std::string> header() const;  // r1_q1, ..., r1_tau6, ..., power, r1_fN, r1_fT, ...
  // Robot r's joint j, quantity 0 q, 1 qd, 2 qdd, 3 qddd, 4 tau (all from 0).
  std::size_t joint_column(int r, int quantity, int j) const {
    return static_cast<std::size_t>(4 + 5 * joints * r + joints * quantity + j);
  }
  std::size_t power_column() const { return static_cast<std::size_t>(4 + 5 * joints * robots); }
  std::size_t contact_column(int r, int force) const {  // force 0 normal, 1 tangential
    return static_cast<std::size_t>(5 + 5 * joints * robots + 2 * r + force);
  }
  // The layout whose header this is; throws io::InputError naming `file` and the first column
  // that differs from every layout's.
  static TrajectoryLayout of_header(const std::string& file, const std::vector<std::string>& header);
};

// trajectory.csv: one row per controller sample.
struct Trajectory {
  std::string file;
  TrajectoryLayout layout;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> rounding;                     // per column: the largest rounding of its text (io::parse_number)
  int column_index(const std::string& name) const;  // throws io::InputError naming the column
  std::vector<double> column(const std::string& name) const;
  std::size_t samples() const { return rows.size(); }
};

// Refused unless the header is one of TrajectoryLayout's, every cell a finite decimal number and
// the rows at least five.
Trajectory read_trajectory(const std::string& file);

struct PlanDirectory;

// The scenario of a plan, of either mode, with the robots placed in the world.
class PlanScenario {
 public:
  explicit PlanScenario(const std::string& scenario_file) : PlanScenario(scenario_file, nullptr) {}
  // The scenario a plan was made from, with the admittance the plan records where the scenario
  // says `admittance: auto` (plan_admittance.hpp): what the table compiler and the SIL bench use.
  explicit PlanScenario(const PlanDirectory& plan);
  PlanScenario(PlanScenario&&) = default;
  ~PlanScenario();

  const std::string& file() const { return file_; }
  int robots() const;
  const scenario::RobotSetup& setup(int r) const;
  // Robot r's chain with its drives, the tool frame at the contact (tool_pose in the flange).
  const robot::AnyChain& chain(int r) const { return chains_[r]; }
  // The grasping arms' kinematics, and a joint-space robot's when it has 6 joints (the table's);
  // throws io::InputError naming the scenario otherwise.
  const task::RobotKinematics& robot(int r) const;
  const scenario::Vec3& gravity_m_s2() const;
  const scenario::Scenario* grasp() const { return grasp_.get(); }  // null in joint-space mode
  const task::TaskModel* task_model() const { return model_.get(); }
  // The model hash of the robots as the controller holds them (robot::fixed_model_hash).
  std::uint64_t model_hash() const;

 private:
  PlanScenario(const std::string& scenario_file, const PlanDirectory* plan);

  std::string file_;
  std::unique_ptr<scenario::Scenario> grasp_;
  std::unique_ptr<scenario::JointScenario> joint_space_;
  std::unique_ptr<task::TaskModel> model_;
  std::unique_ptr<task::RobotKinematics> single_;
  std::vector<robot::AnyChain> chains_;
};

struct PlanDirectory {
  std::string dir;
  nlohmann::json plan;
  Trajectory trajectory;
  double period_s = 0;
  std::string scenario_file() const { return plan.at("scenario_file").get<std::string>(); }
};

// Reads plan.json and trajectory.csv of `dir`; throws io::InputError.
PlanDirectory read_plan_directory(const std::string& dir);

// Throws io::InputError naming `scenario_file` unless it holds the same bytes as the scenario the
// plan was made for: a tool that takes both must not run one plan against another scenario.
void require_plan_scenario(const std::string& scenario_file, const PlanDirectory& plan);

}  // namespace cograsp::planner
