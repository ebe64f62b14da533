// A robot's joint limits from its scenario entry, in the planner's form (one implementation for the
// grasping and the joint-space problems).
#pragma once

#include <vector>

#include "planner_host/planner/problem.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::planner {

// Velocity, acceleration, jerk and, when limited, the torque: the drive file's motor characteristic
// scaled to the scenario's torque at rest, or that torque at every speed.
std::vector<JointLimit> robot_limits(const scenario::RobotSetup& robot);

}  // namespace cograsp::planner
