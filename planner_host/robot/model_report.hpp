// `cograsp model`: kinematics and dynamics of a robot at one state, as a JSON object.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "planner_host/robot/robot_description.hpp"

namespace cograsp::robot {

struct ModelQuery {
  std::vector<double> q, qd, qdd;  // qd, qdd may be empty: zero
  DriveModel drives = DriveModel::rigid_bodies;
  std::array<double, 3> gravity_m_s2{0, 0, -9.81};  // in the base frame
};

// The model at one state, row-major: fk 4 x 4, jacobian 6 x n, mass_matrix n x n.
struct ModelState {
  int joints = 0;
  std::vector<double> fk, jacobian, mass_matrix;
  std::vector<double> gravity, tau;  // holding torques; inverse dynamics (N m)
};

// Throws io::InputError for vectors of the wrong length (named by their CLI options).
ModelState evaluate_model(const RobotDescription& robot, const ModelQuery& query);

// fk (4x4 tip pose in the base frame), jacobian (6 x n, rows vx vy vz wx wy wz, world-expressed,
// at the tip origin), mass_matrix (n x n), gravity (n, holding torques), tau (n, inverse dynamics),
// with query.gravity_m_s2 (default 9.81 m/s^2 along -z of the base frame). Throws io::InputError
// for vectors of the wrong length.
nlohmann::json model_report(const RobotDescription& robot, const ModelQuery& query);

}  // namespace cograsp::robot
