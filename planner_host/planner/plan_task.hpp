// What `cograsp plan` plans for: a cooperative-grasping scenario (two robots and an object) or a
// joint-space scenario (one robot). Both give the sampled problem and, at any s, the joint path and
// the constraint coefficients for writing and checking the trajectory.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner_host/planner/joint_motion.hpp"
#include "planner_host/planner/problem.hpp"
#include "planner_host/scenario/scenario.hpp"
#include "planner_host/task/robot_kinematics.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

struct PathState {
  std::vector<JointMotion> robots;  // q(s), q', q'', q''' per robot
  Sample coefficients;
};

class PlanTask {
 public:
  virtual ~PlanTask() = default;
  virtual const std::string& scenario_file() const = 0;
  virtual const std::string& name() const = 0;
  virtual const scenario::PlannerSettings& settings() const = 0;
  virtual int robots() const = 0;
  virtual const scenario::RobotSetup& robot(int r) const = 0;  // its name, URDF chain and limits
  virtual bool has_contacts() const = 0;
  virtual Problem problem(int N_s, int N_ch) const = 0;
  // Non-const: the inverse kinematics continues from the previous call (call with increasing s).
  virtual PathState at(double s) = 0;
  // The same at any s, independently of earlier calls (the inverse kinematics starts from the
  // path's own walk): for sampling a plan at arbitrary times.
  virtual PathState state_at(double s) const = 0;
  // at() starts over from s = 0, as on a task just loaded.
  virtual void restart() {}
  // The grasp's task model (null for a joint-space path): the grasp-force profile needs it.
  virtual const task::TaskModel* task_model() const { return nullptr; }
};

// Loads a scenario file of either mode; throws io::InputError.
std::unique_ptr<PlanTask> load_plan_task(const std::string& scenario_file);
std::unique_ptr<PlanTask> load_plan_task(const io::YamlNode& scenario);  // a document already read

}  // namespace cograsp::planner
