// The SIL plant: both robots (rigid-body forward dynamics from the shared model, rotor inertia,
// viscous and Coulomb friction, drive torque saturation), the object as a free rigid body (unit
// quaternion), and two surface contacts between the pads and the object's faces: a penalty normal
// force with damping, LuGre bristle friction in the contact plane that really sticks, and LuGre
// torsional friction over the contact patch. Gravity. Integrated by ARKODE (integrator.hpp).
//
// State y: per robot q (6), q' (6); the object's position (3), quaternion (w, x, y, z), velocity (3)
// and angular velocity (3), both in the world; per contact the bristle deflections along the face's
// y and z axes and the torsional bristle (3); with elastic joints, per robot the motor angles θ (6)
// and rates θ' (6), joint side.
//
// Elastic joints (the realistic plant): the link side M(q) q'' + c + g = τ_s − Q_E with the gear
// torque τ_s = K (θ − q) + D (θ' − q'), the motor side B θ'' = τ_a − τ_s − friction(θ'), B = G² J_m
// (Spong's model: the rotor's gyroscopic coupling to the links neglected). The drive's torque loop
// is first order with bandwidth ω: over a tick the command τ_c is constant, so the applied torque
// τ_a = τ_c + (τ_a(t₀) − τ_c) e^{−ω (t − t₀)} is exact without a state of its own.
#pragma once

#include <array>

#include "firmware/model/chain.hpp"
#include "firmware/model/kinematics.hpp"
#include "firmware/model/quantities.hpp"
#include "sim/plant/cholesky.hpp"
#include "sim/plant/lugre.hpp"

namespace cograsp::sim {

using Q = model::DoubleQuantities;
using Vec3 = num::Vec3<double>;
using Mat3 = num::Mat3<double>;
using Pose = model::Pose<Q>;

struct PlantRobot {
  model::Chain<Q, 6> chain;  // the true robot (tool = pad contact frame), possibly perturbed
  Pose base_in_world;        // the true base pose
  std::array<double, 6> gear_ratio{};
  std::array<double, 6> joint_torque_limit{};  // N m joint side: the drives saturate here
  double coulomb_velocity_scale = 0.01;        // rad/s: the drives' Coulomb friction as tanh(q'/this)
  // The realistic plant's drives (PlantSetup::elastic_joints): torque-loop bandwidth (0: the command
  // at once) and the gears' stiffness and damping, joint side.
  std::array<double, 6> torque_bandwidth_hz{};
  std::array<double, 6> gear_stiffness_N_m_per_rad{};
  std::array<double, 6> gear_damping_N_m_s_per_rad{};
};

// The penalty normal force and the friction (lugre.hpp) of a pad on a face.
struct ContactModel {
  double stiffness_N_m = 2e5;  // pad and sensor compliance
  double damping_N_s_m = 400;
  LuGre friction;
  double patch_radius_m = 0.015;  // torsional friction acts at 2/3 of it (uniform pressure disc)
  // The face is finite: the pad touches it only within this distance of the face's origin and less
  // deep than max_depth_m (beyond, the pad is past the face, not in it).
  double face_half_width_m = 0.06;
  double max_depth_m = 0.03;
};

struct PlantObject {
  double mass_kg = 0;
  Mat3 inertia_kg_m2{};         // about the COM, object frame
  std::array<Pose, 2> faces{};  // contact faces in the object frame, x the outward normal
};

struct PlantSetup {
  std::array<PlantRobot, 2> robots;
  PlantObject object;
  ContactModel contact;
  Vec3 gravity{0, 0, -9.81};
  bool elastic_joints = false;  // motor and link apart, coupled by the gears (both robots)
};

struct ContactState {
  double penetration_m = 0;   // > 0: the pad is inside the face
  bool on_face = false;       // the pad point is over the face (within its extent)
  double normal_force_N = 0;  // >= 0
  Vec3 force_on_pad{};        // world
  Vec3 moment_on_pad{};       // world, about the contact point
  Vec3 point{};               // the pad's contact point, world
  std::array<double, 3> bristle_rate{};
  double tangential_force_N = 0;
};

// What depends on a robot's joint angles alone: its kinematics, the pad's pose and Jacobian (world)
// and, when the dynamics ask, the factorised M(q) of the frictionless chain; kept for the last q (an
// implicit stage holds q while Newton moves the velocities, so each stage computes them once).
struct RobotGeometry {
  bool valid = false, has_mass = false;
  std::array<double, 6> q{};
  model::ChainKinematics<Q, 6> kinematics{};
  Pose pad{};
  std::array<Vec3, 6> pad_linear{}, pad_angular{};  // ∂v/∂q'_j, ∂ω/∂q'_j of the pad, world
  Cholesky<6> mass;
};

// A robot's geometry and the pad's velocity at one state.
struct RobotMotion {
  const RobotGeometry* geometry = nullptr;
  Vec3 pad_velocity{}, pad_angular_velocity{};  // world
};

class Plant {
 public:
  static constexpr int kRobotStates = 12;
  static constexpr int kObject = 2 * kRobotStates;  // p 3, quat 4, v 3, w 3
  static constexpr int kBristles = kObject + 13;
  static constexpr int kRigidStates = kBristles + 6;
  static constexpr int kMotors = kRigidStates;  // with elastic joints: per robot θ (6), θ' (6)
  static constexpr int kElasticStates = kMotors + 2 * kRobotStates;

  explicit Plant(const PlantSetup& setup);
  const PlantSetup& setup() const { return setup_; }
  int state_count() const { return setup_.elastic_joints ? kElasticStates : kRigidStates; }

  // Joint torque commands (joint side) from time t on, saturated at the drive limits; the torque
  // loops start from what they apply at t.
  void set_joint_torques(const std::array<std::array<double, 6>, 2>& tau, double t = 0);
  // The torque the drives apply at time t (after the last set_joint_torques), and the torques
  // they apply from the start (a robot holding itself before the run).
  double applied_torque(int robot, int joint, double t) const;
  void set_applied_torques(const std::array<std::array<double, 6>, 2>& tau, double t);
  // The motor side of joint j (what an encoder on the motor reads, joint side): θ and θ' with
  // elastic joints, q and q' otherwise.
  double motor_angle(int robot, int joint, const double* y) const;
  double motor_velocity(int robot, int joint, const double* y) const;
  // While supported the object does not move (it rests on a support removed when the motion starts).
  void set_object_supported(bool s) { supported_ = s; }
  bool object_supported() const { return supported_; }

  // y' = f(t, y) = f_E(t, y) + f_I(y), split for an implicit–explicit method: f_I is all that the
  // contacts, the gears and the drives' Coulomb friction do (stiff: the pads' and the bristles'
  // damping behind the wrist's light links, the gears' strain), f_E the free rigid bodies under the
  // applied torques and gravity. f_I has no position rows, so positions stay fixed while an implicit
  // stage iterates.
  void derivatives(double t, const double* y, double* ydot) const;
  void explicit_derivatives(double t, const double* y, double* ydot) const;
  void implicit_derivatives(const double* y, double* ydot) const;
  // The position rows (joints, object pose, rotors), where f_I is zero for every state.
  bool is_position_row(int i) const;
  // Root functions: the penetration of each contact (onset and loss).
  void roots(const double* y, double* g) const;

  Pose pad_pose(int robot, const double* y) const;  // world
  // How far a point of the pad's contact patch moves per radian of joint j at most (m/rad),
  // |∂p/∂q_j| + the patch radius: what an error of that joint's angle costs at the contact.
  double lever_arm_m(int robot, int joint, const double* y) const;
  Pose object_pose(const double* y) const;
  ContactState contact(int i, const double* y) const;
  // The wrench the object exerts on pad i, in the pad (contact) frame: what its F/T sensor reads.
  void pad_wrench(int i, const double* y, Vec3& force, Vec3& moment) const;
  // Kinetic plus potential energy of robots and object (for the conservation test).
  double energy(const double* y) const;

 private:
  const RobotGeometry& geometry(int r, const double* y) const;
  const RobotGeometry& dynamics_geometry(int r, const double* y) const;  // with M factorised
  RobotMotion motion(int r, const double* y) const;
  ContactState contact_with(int i, const RobotMotion& motion, const double* y) const;
  void free_robot_accelerations(int r, double t, const double* y, double* ydot) const;
  void coupled_robot_accelerations(int r, const double* y, const ContactState& c, double* ydot) const;
  void object_accelerations(const double* y, const ContactState* c, double* ydot) const;

  PlantSetup setup_;
  // The chains the dynamics use: without Coulomb friction (the plant adds it smoothed), and with
  // elastic joints without the drives at all (rotor and friction are on the motor side).
  std::array<model::Chain<Q, 6>, 2> frictionless_;
  std::array<std::array<double, 6>, 2> tau_{};        // commanded, saturated
  std::array<std::array<double, 6>, 2> tau_start_{};  // applied when the command came
  double t_command_ = 0;
  bool supported_ = false;
  mutable std::array<RobotGeometry, 2> geometry_{};  // a plant belongs to one run, on one thread
};

}  // namespace cograsp::sim
