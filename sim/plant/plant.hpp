// The SIL plant: both robots (rigid-body forward dynamics from the shared model, rotor inertia,
// viscous and Coulomb friction, drive torque saturation), the object as a free rigid body (unit
// quaternion), and two surface contacts between the pads and the object's faces: a penalty normal
// force with damping, LuGre bristle friction in the contact plane that really sticks, and LuGre
// torsional friction over the contact patch. Gravity. Integrated by CVODE (integrator.hpp).
//
// State y: per robot q (6), q' (6); the object's position (3), quaternion (w, x, y, z), velocity (3)
// and angular velocity (3), both in the world; per contact the bristle deflections along the face's
// y and z axes and the torsional bristle (3).
#pragma once

#include <array>

#include "firmware/model/chain.hpp"
#include "firmware/model/quantities.hpp"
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

struct RobotMotion;  // plant.cpp

class Plant {
 public:
  static constexpr int kRobotStates = 12;
  static constexpr int kObject = 2 * kRobotStates;  // p 3, quat 4, v 3, w 3
  static constexpr int kBristles = kObject + 13;
  static constexpr int kStates = kBristles + 6;

  explicit Plant(const PlantSetup& setup);
  const PlantSetup& setup() const { return setup_; }

  // Joint torques (joint side) held until the next call; saturated at the drive limits.
  void set_joint_torques(const std::array<std::array<double, 6>, 2>& tau);
  // While supported the object does not move (it rests on a support removed when the motion starts).
  void set_object_supported(bool s) { supported_ = s; }
  bool object_supported() const { return supported_; }

  void derivatives(const double* y, double* ydot) const;
  // Root functions: the penetration of each contact (onset and loss).
  void roots(const double* y, double* g) const;

  Pose pad_pose(int robot, const double* y) const;  // world
  Pose object_pose(const double* y) const;
  ContactState contact(int i, const double* y) const;
  // The wrench the object exerts on pad i, in the pad (contact) frame: what its F/T sensor reads.
  void pad_wrench(int i, const double* y, Vec3& force, Vec3& moment) const;
  // Kinetic plus potential energy of robots and object (for the conservation test).
  double energy(const double* y) const;

 private:
  ContactState contact_with(int i, const RobotMotion& motion, const double* y) const;

  PlantSetup setup_;
  std::array<model::Chain<Q, 6>, 2> frictionless_;  // the chains without Coulomb friction
  std::array<std::array<double, 6>, 2> tau_{};
  bool supported_ = false;
};

}  // namespace cograsp::sim
