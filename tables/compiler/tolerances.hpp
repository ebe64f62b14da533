// How closely the firmware's interpolation of a table must reproduce the plan, per signal and
// output order, at every controller sample (docs/table-format.md, "Choosing the knots").
#pragma once

#include <array>

#include "tables/format/table_format.hpp"

namespace cograsp::tables {

// Largest allowed |table - plan| per signal and output order (joint and tool: position, velocity,
// acceleration; rotation entries; angular velocity and acceleration; normal force; the admittance's
// task inertia).
struct Tolerances {
  std::array<std::array<double, 3>, kSignalsPerRobot> limit{{
      {1e-6, 1e-4, 1e-2},  // rad, rad/s, rad/s²
      {1e-6, 1e-4, 1e-2},  // m, m/s, m/s²
      {1e-6, 0, 0},        // rotation matrix entries
      {1e-4, 1e-2, 0},     // rad/s, rad/s²
      {0.5, 0, 0},         // N
      {1e-5, 0, 0},        // 1/√kg of 1/√diag Λ_E, linear rows (about 1e-5 relative)
      {1e-4, 0, 0},        // 1/√(kg m²), angular rows
      {1e-6, 0, 0},        // m, the penetration offset
      {1e-7, 1e-5, 0},     // rad, rad/s: the gears' deflection and its rate
  }};
};

// The defaults with the position, velocity and acceleration entries (joint, tool, rotation, angular)
// set to the given ones, as `cograsp table --position-tol ...` takes them.
Tolerances motion_tolerances(double position, double velocity, double acceleration);

}  // namespace cograsp::tables
