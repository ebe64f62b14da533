// A plan directory as `cograsp plan` wrote it, read back for the tools that take one (`verify`,
// `table compile`, `sil`): plan.json, trajectory.csv and the scenario the plan was made for, with
// its robots. Errors name the file, the line and the column.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/robot_kinematics.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

// trajectory.csv: one row per controller sample.
struct Trajectory {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> rounding;                     // per column: the largest rounding of its text (io::parse_number)
  int column_index(const std::string& name) const;  // throws io::InputError naming the column
  std::vector<double> column(const std::string& name) const;
  std::size_t samples() const { return rows.size(); }
};

// The columns of trajectory.csv for `robots` robots, with or without contact forces: the writer's
// header and what the reader requires.
std::vector<std::string> trajectory_header(int robots, bool contacts);

// Refused unless the header is one of trajectory_header's, every cell a finite decimal number and
// the rows at least five.
Trajectory read_trajectory(const std::string& file);

// The scenario of a plan, of either mode, with the robots placed in the world.
class PlanScenario {
 public:
  explicit PlanScenario(const std::string& scenario_file);
  PlanScenario(PlanScenario&&) = default;
  ~PlanScenario();

  const std::string& file() const { return file_; }
  int robots() const;
  const task::RobotKinematics& robot(int r) const;
  const scenario::Vec3& gravity_m_s2() const;
  const scenario::Scenario* grasp() const { return grasp_.get(); }  // null in joint-space mode
  const task::TaskModel* task_model() const { return model_.get(); }
  // The model hash of the robots as the controller holds them (robot::fixed_model_hash).
  std::uint64_t model_hash() const;

 private:
  std::string file_;
  std::unique_ptr<scenario::Scenario> grasp_;
  std::unique_ptr<scenario::JointScenario> joint_space_;
  std::unique_ptr<task::TaskModel> model_;
  std::unique_ptr<task::RobotKinematics> single_;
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
