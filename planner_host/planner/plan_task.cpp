#include "planner_host/planner/plan_task.hpp"

#include "planner_host/planner/joint_problem.hpp"
#include "planner_host/planner/task_problem.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {
namespace {

class GraspTask : public PlanTask {
 public:
  explicit GraspTask(const io::YamlNode& root)
      : scenario_(scenario::load_scenario(root)), model_(scenario_), near_(model_.configuration(0.0)) {}
  const std::string& scenario_file() const override { return scenario_.file; }
  const std::string& name() const override { return scenario_.name; }
  const scenario::PlannerSettings& settings() const override { return scenario_.planner; }
  int robots() const override { return 2; }
  const scenario::RobotSetup& robot(int r) const override { return scenario_.robots[r]; }
  bool has_contacts() const override { return true; }
  Problem problem(int N_s, int N_ch) const override { return build_task_problem(model_, N_s, N_ch); }
  PathState at(double s) override {
    const task::PathPoint p = model_.at(s, near_);
    for (int r = 0; r < 2; ++r) near_[r] = p.robots[r].joint.q;
    return state(p);
  }
  PathState state_at(double s) const override { return state(model_.at(s)); }
  void restart() override { near_ = model_.configuration(0.0); }
  const task::TaskModel* task_model() const override { return &model_; }

 private:
  PathState state(const task::PathPoint& p) const {
    PathState st;
    for (int r = 0; r < 2; ++r) st.robots.push_back(joint_motion(p.robots[r].joint));
    st.coefficients = task_sample(p, scenario_.contact.friction_coefficient);
    return st;
  }
  scenario::Scenario scenario_;
  task::TaskModel model_;
  task::Configuration near_;
};

class JointTask : public PlanTask {
 public:
  explicit JointTask(const io::YamlNode& root)
      : scenario_(scenario::load_joint_scenario(root)), path_(scenario_), model_(scenario_) {}
  const std::string& scenario_file() const override { return scenario_.file; }
  const std::string& name() const override { return scenario_.name; }
  const scenario::PlannerSettings& settings() const override { return scenario_.planner; }
  int robots() const override { return 1; }
  const scenario::RobotSetup& robot(int) const override { return scenario_.robot; }
  bool has_contacts() const override { return false; }
  Problem problem(int N_s, int N_ch) const override { return build_joint_problem(scenario_, path_, N_s, N_ch); }
  PathState at(double s) override { return state_at(s); }
  PathState state_at(double s) const override {
    PathState st;
    st.robots.push_back(path_.at(s));
    st.coefficients = joint_sample(model_, st.robots[0]);
    st.coefficients.s = s;
    return st;
  }

 private:
  scenario::JointScenario scenario_;
  JointPath path_;
  JointModel model_;
};

}  // namespace

std::unique_ptr<PlanTask> load_plan_task(const std::string& file) {
  return load_plan_task(io::YamlNode::load_file(file));
}

std::unique_ptr<PlanTask> load_plan_task(const io::YamlNode& root) {
  if (scenario::scenario_mode(root) == "joint_space") return std::make_unique<JointTask>(root);
  return std::make_unique<GraspTask>(root);
}

}  // namespace cograsp::planner
