// The controller's scalar policy: the robot model's quantities, the hardware interface's formats,
// and the controller's own quantities (gains, task-space masses). Fixed point for the image, double
// for the host reference; the controller is written once over either (controller.hpp).
#pragma once

#include "firmware/model/fixed_model.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "firmware/model/quantities.hpp"
#include "hal/formats.hpp"

namespace cograsp::control {

struct FixedControl {
  using Model = model::FixedQuantities;
  using Hal = hal::FixedFormats;
  using JacobianEntry = model::JacobianEntry;        // J and J^-1 entries, Q10.21
  using TaskMassLinear = model::TaskMassLinear;      // diag Λ, kg, Q15.16
  using TaskMassAngular = model::TaskMassAngular;    // diag Λ, kg m², Q7.24
  using TaskMomentLinear = model::TaskMomentLinear;  // M x_k intermediates
  using TaskMomentAngular = model::TaskMomentAngular;
  using LinearStiffness = num::Fixed<14>;   // k_1..k_3, N/m, ±131072
  using AngularStiffness = num::Fixed<16>;  // k_4..k_6, N m/rad, ±32768
  // The admittance's coefficients (admittance.hpp): 2 ξ √k / √k_M (σ times it is d/m), 1/m, d/m.
  using DampingGainLinear = num::Fixed<17>;    // kg^1/2 / s, ±16384 (ξ ≤ 10, k ≤ 6e5 N/m)
  using DampingGainAngular = num::Fixed<20>;   // (kg m²)^1/2 / s, ±2048
  using InverseMassLinear = num::Fixed<28>;    // 1/m_i, 1/kg, ±8 (m_i ≥ 1/8 kg)
  using InverseMassAngular = num::Fixed<20>;   // 1/m_i, 1/(kg m²), ±2048 (m_i ≥ 1/2048 kg m²)
  using DampingRate = num::Fixed<18>;          // d_i/m_i, 1/s, ±8192
  using PositionGain = num::Fixed<12>;         // K_P, N m/rad, ±524288
  using VelocityGain = num::Fixed<16>;         // K_D, N m s/rad, ±32768
  using InverseGear = num::Fixed<30>;          // 1/G, |G| >= 1
  using ForceCorrectionGain = num::Fixed<31>;  // m/N per cycle, ±1 (ω_I Δt / k₁ ≈ 6e-7)
  using Seconds = num::Fixed<31>;              // the period, < 1 s
  using Count = num::Fixed<0>;                 // cycle counts as numbers
};

struct DoubleControl {
  using Model = model::DoubleQuantities;
  using Hal = hal::DoubleFormats;
  using JacobianEntry = double;
  using TaskMassLinear = double;
  using TaskMassAngular = double;
  using TaskMomentLinear = double;
  using TaskMomentAngular = double;
  using LinearStiffness = double;
  using AngularStiffness = double;
  using DampingGainLinear = double;
  using DampingGainAngular = double;
  using InverseMassLinear = double;
  using InverseMassAngular = double;
  using DampingRate = double;
  using PositionGain = double;
  using VelocityGain = double;
  using InverseGear = double;
  using ForceCorrectionGain = double;
  using Seconds = double;
  using Count = double;
};

}  // namespace cograsp::control
