// The controller's fixed-point formats, one per quantity: Fixed<F> holds raw / 2^F in 32 bits, so
// the range is ±2^(31-F) and the resolution 2^-F. Why each format is what it is, and why nothing
// overflows within the shipped robots' limits: docs/fixed-point-scaling.md (checked by
// tests/unit/model/scaling_plan_test.cpp).
#pragma once

#include "firmware/num/fixed_math.hpp"

namespace cograsp::model {

struct FixedQuantities {
  // Dimensionless (rotation entries, unit axes, sin, cos), kept in ±1.25 rather than ±2: a product
  // with any 32-bit value is then below 1.25 2^61, so the three-term sums of rotations and dot
  // products cannot leave 64 bits and accumulate without saturation tests (fixed.hpp). 1.25 holds
  // everything the controller keeps in Real: |entries| <= 1 and log(R)'s series factor <= 1.242.
  using Real = num::Fixed<30, -(5 << 28), 5 << 28>;  // ±1.25   9.3e-10
  using Angle = num::Fixed<25>;                      // ±64 rad      3.0e-8 rad
  using AngularVelocity = num::Fixed<24>;            // ±128 rad/s   6.0e-8 rad/s
  using AngularAcceleration = num::Fixed<18>;        // ±8192 rad/s² 3.8e-6 rad/s²
  using Length = num::Fixed<28>;                     // ±8 m         3.7e-9 m
  using LinearVelocity = num::Fixed<24>;             // ±128 m/s     6.0e-8 m/s
  using LinearAcceleration = num::Fixed<17>;         // ±16384 m/s²  7.6e-6 m/s²
  using Mass = num::Fixed<24>;                       // ±128 kg      6.0e-8 kg
  using MassMoment = num::Fixed<24>;                 // ±128 kg m    6.0e-8 kg m
  // Kept in ±64 kg m² (the bound is 25) so that Θ ω accumulates like a rotation row, see Real.
  using Inertia = num::Fixed<24, -(1 << 30), 1 << 30>;  // ±64 kg m²   6.0e-8 kg m²
  using AngularMomentum = num::Fixed<20>;               // ±2048 kg m²/s
  using Force = num::Fixed<15>;                         // ±65536 N     3.1e-5 N
  using Torque = num::Fixed<16>;                        // ±32768 N m   1.5e-5 N m
  using Damping = num::Fixed<24>;                       // ±128 N m s/rad
  using Ratio = num::Fixed<20>;                         // ±2048
  // 1/√diag Λ_E of the admittance's task inertia (38), read from the table: linear rows 1/√kg
  // (Λ ≥ 1/64 kg), angular rows 1/√(kg m²) (Λ ≥ 1/1024 kg m²).
  using InverseRootMass = num::Fixed<28>;     // ±8 kg^-1/2
  using InverseRootInertia = num::Fixed<26>;  // ±32 (kg m²)^-1/2
};

}  // namespace cograsp::model
