// What the table gives the controller for one robot at one controller sample: the admittance loop's
// desired motion (eq. 10) in joint space and in task space (base frame, contact frame), the planned
// normal force and the admittance's task inertia.
#pragma once

#include "firmware/model/chain.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "firmware/num/mat3.hpp"
#include "firmware/num/vec3.hpp"

namespace cograsp::tables {

template <class Q>
struct RobotReferenceT {
  model::JointVector<typename Q::Angle, 6> q;                       // q_d, with the virtual penetration
  model::JointVector<typename Q::AngularVelocity, 6> dq;            // q'_d
  model::JointVector<typename Q::AngularAcceleration, 6> ddq;       // q''_d
  num::Vec3<typename Q::Length> position;                           // r_E,d
  num::Vec3<typename Q::LinearVelocity> velocity;                   // v_E,d
  num::Vec3<typename Q::LinearAcceleration> acceleration;           // v'_E,d
  num::Mat3<typename Q::Real> rotation;                             // R_E,d
  num::Vec3<typename Q::AngularVelocity> angular_velocity;          // ω_E,d
  num::Vec3<typename Q::AngularAcceleration> angular_acceleration;  // ω'_E,d
  typename Q::Force normal_force;                                   // planned f_N (zero without contact)
  // The admittance's task inertia (38) along the plan: 1/√diag Λ_E(q_d), contact frame (zero without
  // contact), so that the cycle needs neither M(q) nor Λ, nor a root or a division for them.
  num::Vec3<typename Q::InverseRootMass> inverse_root_mass;        // rows 1-3
  num::Vec3<typename Q::InverseRootInertia> inverse_root_inertia;  // rows 4-6
  // Δx(t) − Δx0 along the contact normal: the motion-aware virtual penetration beyond the constant
  // one q_d and r_E,d hold (zero without contact).
  typename Q::Length penetration_offset;
  // The gears' planned deflection τ/K and its rate (zero for rigid drives and without contact).
  model::JointVector<typename Q::Angle, 6> gear_deflection;
  model::JointVector<typename Q::AngularVelocity, 6> gear_deflection_rate;
};

// What the table reader produces.
using RobotReference = RobotReferenceT<model::FixedQuantities>;

}  // namespace cograsp::tables
