// Why a table was refused. The controller latches the code and stays in its safe state.
#pragma once

#include <cstdint>

namespace cograsp::tables {

enum class TableError : std::uint8_t {
  ok = 0,
  too_short,           // fewer bytes than a header and a CRC
  bad_magic,           // not "CGTB"
  bad_version,         // a format version this reader does not know
  bad_header_size,     // header size field is not 64
  size_mismatch,       // total size field differs from the bytes given (truncated or padded)
  bad_crc,             // the bytes were changed
  bad_robot_count,     // not 1..2, or not what the controller drives
  bad_joint_count,     // not 6
  wrong_period,        // made for another controller period
  bad_largest_gap,     // 0 or more than kMaxKnotGap samples
  bad_knot_count,      // fewer than 2 or more than kMaxKnots knots
  bad_sample_count,    // not the last knot's sample + 1
  bad_payload_layout,  // offsets, stride or payload size do not add up
  bad_flags,           // unknown flag bits, or contact signals not as the controller expects
  bad_extra_orders,    // extra orders not 0 or 1
  model_mismatch,      // made for other robots (model hash)
  signal_mismatch,     // directory: signal, robot, components, orders or Q format not as expected
  knot_not_monotonic,  // knot samples not from 0 up by 1..largest gap, or no gap as large
  not_at_rest,         // first or last knot moves: the motion must start and end at rest
  // The values against the robots the controller drives (table_envelope.hpp):
  joint_out_of_range,        // a joint position outside the joint's range
  velocity_over_limit,       // a joint velocity beyond its limit
  acceleration_over_limit,   // a joint acceleration beyond its limit
  discontinuous,             // a joint jumps between knots farther than its limits allow
  not_a_rotation,            // a tool rotation entry beyond 1
  tool_beyond_reach,         // a tool position or motion no motion inside the joint limits makes
  force_outside_band,        // the planned normal force outside the grasp-force band
  not_positive,              // a task inertia signal (1/sqrt of a mass or inertia) not positive
  penetration_out_of_range,  // the penetration offset beyond the grasp-force correction's limit
  deflection_out_of_range,   // a gear's deflection beyond its torque limit's, or its rate beyond q̇_max
};

constexpr const char* describe(TableError e) {
  switch (e) {
    case TableError::ok:
      return "ok";
    case TableError::too_short:
      return "too short for a header and a CRC";
    case TableError::bad_magic:
      return "not a cograsp table (magic is not CGTB)";
    case TableError::bad_version:
      return "unknown format version";
    case TableError::bad_header_size:
      return "header size is not 64";
    case TableError::size_mismatch:
      return "size field differs from the file size (truncated or padded)";
    case TableError::bad_crc:
      return "CRC-32 mismatch (corrupted)";
    case TableError::bad_robot_count:
      return "robot count is not the controller's";
    case TableError::bad_joint_count:
      return "joints per robot is not 6";
    case TableError::wrong_period:
      return "made for another controller period";
    case TableError::bad_largest_gap:
      return "largest knot gap outside 1..64 samples";
    case TableError::bad_knot_count:
      return "knot count outside 2..2^20";
    case TableError::bad_sample_count:
      return "sample count is not the last knot's sample + 1";
    case TableError::bad_payload_layout:
      return "payload offset, stride or size inconsistent";
    case TableError::bad_flags:
      return "flags unknown or contact signals not as expected";
    case TableError::bad_extra_orders:
      return "extra orders not 0 or 1";
    case TableError::model_mismatch:
      return "made for other robots (model hash mismatch)";
    case TableError::signal_mismatch:
      return "signal directory differs from the controller's (signals, orders, Q formats)";
    case TableError::knot_not_monotonic:
      return "knot samples not increasing from 0 by 1..largest gap, or the largest gap not among them";
    case TableError::not_at_rest:
      return "first or last knot is not at rest";
    case TableError::joint_out_of_range:
      return "a joint position outside the joint's range";
    case TableError::velocity_over_limit:
      return "a joint velocity beyond its limit";
    case TableError::acceleration_over_limit:
      return "a joint acceleration beyond its limit";
    case TableError::discontinuous:
      return "a joint jumps between knots farther than its velocity or acceleration limit allows";
    case TableError::tool_beyond_reach:
      return "a tool position, velocity or acceleration beyond what the joint limits allow";
    case TableError::not_a_rotation:
      return "a tool rotation entry beyond 1";
    case TableError::force_outside_band:
      return "the planned normal force outside the grasp-force band";
    case TableError::not_positive:
      return "a task inertia (1/sqrt of a mass or inertia) not positive";
    case TableError::penetration_out_of_range:
      return "the penetration offset beyond the grasp-force correction's limit";
    case TableError::deflection_out_of_range:
      return "a gear's deflection beyond what its torque limit gives, or its rate beyond the velocity limit";
  }
  return "unknown error";
}

}  // namespace cograsp::tables
