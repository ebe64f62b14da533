#include "planner_host/planner/plan_task.hpp"

#include "planner_host/planner/joint_problem.hpp"
#include "planner_host/planner/task_problem.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {
namespace {

class GraspTask : public PlanTask {
 public:
  explicit GraspTask(const std::string& file)
      : scenario_(scenario::load_scenario(file)), model_(scenario_), near_(model_.configuration(0.0)) {}
  const std::string& scenario_file() const override { return scenario_.file; }
  const std::string& name() const override { return scenario_.name; }
  const scenario::PlannerSettings& settings() const override { return scenario_.planner; }
  int robots() const override { return 2; }
  bool has_contacts() const override { return true; }
  Problem problem(int N_s, int N_ch) const override { return build_task_problem(model_, N_s, N_ch); }
  PathState at(double s) override {
    const task::PathPoint p = model_.at(s, near_);
    PathState st;
    for (int r = 0; r < 2; ++r) {
      st.robots.push_back(p.robots[r].joint);
      near_[r] = p.robots[r].joint.q;
    }
    st.coefficients = task_sample(p, scenario_.contact.friction_coefficient);
    return st;
  }

 private:
  scenario::Scenario scenario_;
  task::TaskModel model_;
  task::Configuration near_;
};

class JointTask : public PlanTask {
 public:
  explicit JointTask(const std::string& file)
      : scenario_(scenario::load_joint_scenario(file)), path_(scenario_), kinematics_(scenario_.robot) {}
  const std::string& scenario_file() const override { return scenario_.file; }
  const std::string& name() const override { return scenario_.name; }
  const scenario::PlannerSettings& settings() const override { return scenario_.planner; }
  int robots() const override { return 1; }
  bool has_contacts() const override { return false; }
  Problem problem(int N_s, int N_ch) const override { return build_joint_problem(scenario_, path_, N_s, N_ch); }
  PathState at(double s) override {
    PathState st;
    st.robots.push_back(path_.at(s));
    st.coefficients = joint_sample(scenario_, kinematics_.chain(), st.robots[0]);
    st.coefficients.s = s;
    return st;
  }

 private:
  scenario::JointScenario scenario_;
  JointPath path_;
  task::RobotKinematics kinematics_;
};

}  // namespace

std::unique_ptr<PlanTask> load_plan_task(const std::string& file) {
  if (scenario::scenario_mode(file) == "joint_space") return std::make_unique<JointTask>(file);
  return std::make_unique<GraspTask>(file);
}

}  // namespace cograsp::planner
