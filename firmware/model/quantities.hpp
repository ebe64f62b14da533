// The physical quantities the robot model computes with, as a policy type.
//
// Every algorithm in firmware/model is a template over a policy Q that names one type per quantity.
// On the host all of them are double (DoubleQuantities); the firmware's fixed-point policy gives each
// its own Q format (docs/fixed-point-scaling.md). Generic code converts between them with
// num::narrow, so the compiler checks that a length is never stored where a torque belongs.
#pragma once

namespace cograsp::model {

struct DoubleQuantities {
  using Real = double;                 // dimensionless: rotation entries, sin, cos, unit axes
  using Angle = double;                // rad
  using AngularVelocity = double;      // rad/s
  using AngularAcceleration = double;  // rad/s^2
  using Length = double;               // m
  using LinearVelocity = double;       // m/s
  using LinearAcceleration = double;   // m/s^2
  using Mass = double;                 // kg
  using MassMoment = double;           // kg m   (first moment of mass)
  using Inertia = double;              // kg m^2
  using AngularMomentum = double;      // kg m^2/s
  using Force = double;                // N
  using Torque = double;               // N m
  using Damping = double;              // N m s/rad (joint-side viscous friction)
  using Ratio = double;                // gear ratio, motor turns per joint turn
  using InverseRootMass = double;      // kg^-1/2
  using InverseRootInertia = double;   // (kg m^2)^-1/2
};

}  // namespace cograsp::model
