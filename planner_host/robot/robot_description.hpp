// A robot as the host knows it: the serial chain between two URDF links with names, limits and the
// drives' data, all in double. `make_chain` turns it into the fixed-size parameter struct the generic
// kinematics and dynamics take.
#pragma once

#include <string>
#include <vector>

#include "firmware/model/chain.hpp"
#include "firmware/model/quantities.hpp"

namespace cograsp::robot {

using Q = model::DoubleQuantities;

struct JointLimits {
  double lower_rad;  // -inf/inf for a continuous joint
  double upper_rad;
  double velocity_rad_s;
  double effort_N_m;
};

// One point of the motor characteristic: at joint speed |q̇| the drive gives at most |Q| (joint side).
struct TorqueSpeedPoint {
  double speed_rad_s;
  double torque_N_m;
};

// Drive data on the motor side, as data sheets give them (see docs/robot-model.md for the file).
struct DriveData {
  double gear_ratio = 0;                       // motor turns per joint turn, sign = direction
  double rotor_inertia_kg_m2 = 0;              // J_m
  double viscous_N_m_s_per_rad = 0;            // B
  double coulomb_positive_N_m = 0;             // T_c+ (>= 0)
  double coulomb_negative_N_m = 0;             // T_c- (<= 0)
  std::vector<TorqueSpeedPoint> torque_speed;  // joint side; empty: constant effort limit
  // What the SIL's realistic plant adds between command and joint (docs/sil.md); 0: not given.
  double torque_bandwidth_hz = 0;         // the drive's torque loop, first order
  double gear_stiffness_N_m_per_rad = 0;  // joint side, motor to link
  double gear_damping_N_m_s_per_rad = 0;
};

// A drive's torque-loop bandwidth where its drive file gives none (the SIL plant, the contact loop).
constexpr double kDefaultTorqueBandwidthHz = 800;

struct JointDescription {
  std::string name;
  model::JointGeometry<Q> geometry;
  model::BodyInertia<Q> body;  // link and every link fixed to it
  JointLimits limits;
  double urdf_damping_N_m_s_per_rad = 0;  // <dynamics damping>, joint side
  double urdf_friction_N_m = 0;           // <dynamics friction>, joint side
  DriveData drive;
  bool has_drive = false;
};

struct RobotDescription {
  std::string name;
  std::string urdf_file;
  std::string drive_file;  // empty: no drive data loaded
  std::string base_link;
  std::string tip_link;
  std::vector<JointDescription> joints;
  std::vector<std::string> urdf_joints;  // every joint of the URDF, on the chain or not
  model::Pose<Q> tool;                   // tip link frame in the frame of the last joint
  std::vector<std::string> warnings;     // accepted, worth a word (file:line: what)
};

// The largest |Q| (joint side) the drive of joint j gives at joint speed |qd|: the motor
// characteristic interpolated linearly, held at its last value beyond the last point; without a
// characteristic, the URDF effort limit.
double torque_limit(const JointDescription& joint, double qd_rad_s);

enum class DriveModel {
  rigid_bodies,  // no rotor inertia, no friction
  with_drives,   // reflected rotor inertia, drive friction and URDF <dynamics>
};

template <int N>
model::Chain<Q, N> make_chain(const RobotDescription& robot, DriveModel drives);

}  // namespace cograsp::robot
