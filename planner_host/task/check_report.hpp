// `cograsp check`: what a scenario asks of the robots, for a person to read before planning.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner_host/task/task_model.hpp"

namespace cograsp::task {

// Path length and rotation, reachability, the smallest manipulability and largest condition number
// along the path, each joint's range used, the grasp force and the friction coefficient.
nlohmann::json check_report(const TaskModel& model);
std::string format_check_report(const nlohmann::json& report);

}  // namespace cograsp::task
