// What the table gives the controller for one robot at one controller sample: the admittance loop's
// desired motion (eq. 10) in joint space and in task space (base frame, contact frame), and the
// planned normal force.
#pragma once

#include "firmware/model/chain.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "firmware/num/mat3.hpp"
#include "firmware/num/vec3.hpp"

namespace cograsp::tables {

struct RobotReference {
  using FQ = model::FixedQuantities;
  model::JointVector<FQ::Angle, 6> q;                       // q_d, with the virtual penetration
  model::JointVector<FQ::AngularVelocity, 6> dq;            // q'_d
  model::JointVector<FQ::AngularAcceleration, 6> ddq;       // q''_d
  num::Vec3<FQ::Length> position;                           // r_E,d
  num::Vec3<FQ::LinearVelocity> velocity;                   // v_E,d
  num::Vec3<FQ::LinearAcceleration> acceleration;           // v'_E,d
  num::Mat3<FQ::Real> rotation;                             // R_E,d
  num::Vec3<FQ::AngularVelocity> angular_velocity;          // ω_E,d
  num::Vec3<FQ::AngularAcceleration> angular_acceleration;  // ω'_E,d
  FQ::Force normal_force;                                   // planned f_N (zero without contact)
};

}  // namespace cograsp::tables
