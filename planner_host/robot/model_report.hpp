// `cograsp model`: kinematics and dynamics of a robot at one state, as a JSON object.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

struct ModelQuery {
  std::vector<double> q, qd, qdd;  // qd, qdd may be empty: zero
  DriveModel drives = DriveModel::rigid_bodies;
};

// fk (4x4 tip pose in the base frame), jacobian (6 x n, rows vx vy vz wx wy wz, world-expressed,
// at the tip origin), mass_matrix (n x n), gravity (n, holding torques), tau (n, inverse dynamics),
// with gravity 9.81 m/s^2 along -z of the base frame. Throws io::InputError for vectors of the wrong
// length.
nlohmann::json model_report(const RobotDescription& robot, const ModelQuery& query);

}  // namespace cograsp::robot
