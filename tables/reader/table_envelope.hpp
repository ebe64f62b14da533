// What a table's values must stay inside, for the robots the controller drives: a table that passes
// its CRC can still be wrong (made for another robot, edited, written by a buggy compiler), so the
// controller holds every knot against its own configuration before the first cycle.
#pragma once

#include <cstdint>

#include "tables/format/table_format.hpp"
#include "tables/reader/table_error.hpp"

namespace cograsp::tables {

// Raw values in the formats of the joint_position and normal_force signals (table_format.hpp):
// q Q6.25 rad, q̇ Q7.24 rad/s, q̈ Q13.18 rad/s², f_N Q16.15 N. The margins are the caller's:
// the envelope is the limit already widened by what the controller tolerates.
struct JointEnvelope {
  std::int32_t q_min = 0, q_max = 0;
  std::int32_t qd_max = 0;
  std::int32_t qdd_max = 0;
  std::int32_t deflection_max = 0;  // |τ/K| of the gear, Q6.25 rad (0: a rigid drive); its rate ≤ qd_max
};

// Bounds of the tool signals that any motion inside the joint limits keeps (per component, in the
// formats of table_format.hpp): |r| Q3.28 m, |v| Q7.24 m/s, |a| Q14.17 m/s², |ω| Q7.24 rad/s,
// |ω̇| Q13.18 rad/s². Loose, but no table made for these robots can leave them.
struct ToolEnvelope {
  std::int32_t reach = 0;
  std::int32_t speed = 0, acceleration = 0;
  std::int32_t angular_speed = 0, angular_acceleration = 0;
};

struct TableEnvelope {
  JointEnvelope joints[kMaxRobots][kJoints];
  ToolEnvelope tools[kMaxRobots];
  std::int32_t normal_force_min = 0, normal_force_max = 0;
  std::int32_t penetration_offset_max = 0;  // |Δx − Δx0|, Q3.28 m
};

// Where a table left its envelope: the signal, robot (from 0), component (the joint for the joint
// signals) and the sample of the knot.
struct TableFinding {
  SignalKind signal = SignalKind::joint_position;
  std::uint8_t robot = 0;
  std::uint8_t component = 0;
  std::uint32_t sample = 0;
};

class TableView;

// Every knot of an open view against the envelope: joint positions inside their range, velocities
// and accelerations inside their limits, the tool's position and motion inside its bounds, the
// planned normal force inside its band, the penetration offset inside its bound, rotations of
// unit size, positive task inertias, and continuity: from one knot to the next a joint moves no
// farther than its velocity limit allows over the knot interval (mean value theorem), and its
// velocity changes no more than the acceleration limit allows. On a finding, `where` says where.
TableError check_table_values(const TableView& view, const TableEnvelope& envelope, TableFinding& where);

}  // namespace cograsp::tables
