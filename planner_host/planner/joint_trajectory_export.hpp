// trajectory.json: a plan's samples as ROS trajectory_msgs/JointTrajectory messages, one per robot
// in the scenario's order (an array), with the message's own field names so that ROS tools take
// them as they are (rosidl_runtime_py.set_message_fields): header.frame_id the robot's base link,
// joint_names from its URDF, points[] with positions [rad], velocities [rad/s], accelerations
// [rad/s²], effort [N m] and time_from_start {sec, nanosec}.
#pragma once

#include <nlohmann/json.hpp>

#include "planner_host/planner/plan_task.hpp"
#include "planner_host/planner/sampled_trajectory.hpp"

namespace cograsp::planner {

nlohmann::json joint_trajectories(const PlanTask& task, const TrajectoryTable& table);

}  // namespace cograsp::planner
