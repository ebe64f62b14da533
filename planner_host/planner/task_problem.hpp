// The planning problem of a cooperative-grasping task: both robots' joints, their torques with the
// object's share, the power of both, and both contacts, sampled at the grid points and checkpoints.
#pragma once

#include "planner_host/planner/problem.hpp"
#include "planner_host/task/task_model.hpp"

namespace cograsp::planner {

Problem build_task_problem(const task::TaskModel& model, int N_s, int N_ch);

// The coefficients of one task path point as a problem sample.
Sample task_sample(const task::PathPoint& p, double mu);

}  // namespace cograsp::planner
