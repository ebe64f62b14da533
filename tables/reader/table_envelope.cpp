#include "tables/reader/table_envelope.hpp"

#include "tables/reader/table_view.hpp"

namespace cograsp::tables {
namespace {

constexpr int kJointSignal = 0;
constexpr int kToolPositionSignal = 1;
constexpr int kRotationSignal = 2;
constexpr int kAngularVelocitySignal = 3;
constexpr int kForceSignal = 4;
constexpr int kInverseRootMassSignal = 5;
constexpr int kInverseRootInertiaSignal = 6;
constexpr int kPenetrationOffsetSignal = 7;
constexpr int kGearDeflectionSignal = 8;

// Rotation entries in Q1.30 may exceed 1 by the compiler's rounding, not more.
constexpr std::int64_t kUnitQ30 = std::int64_t{1} << 30;
constexpr std::int64_t kRotationToleranceLsb = 4096;  // 3.8e-6
// Continuity is judged to within a few LSB of the stored values' rounding.
constexpr std::int64_t kContinuityToleranceLsb = 4;

std::int64_t distance(std::int32_t a, std::int32_t b) {
  const std::int64_t d = std::int64_t{a} - b;
  return d < 0 ? -d : d;
}

class Checker {
 public:
  Checker(const TableView& view, const TableEnvelope& envelope, TableFinding& where)
      : view_(view), envelope_(envelope), where_(where) {}

  // Values first, then steps, so that a value out of its envelope is named as such and not as the
  // jump it makes from its neighbour.
  TableError run() {
    const TableHeader& h = view_.header();
    for (std::uint32_t k = 0; k < h.knot_count; ++k)
      for (int r = 0; r < h.robots; ++r) {
        TableError e = joints_at(k, r);
        if (e == TableError::ok) e = tool_at(k, r);
        if (e == TableError::ok) e = rotation_at(k, r);
        if (e == TableError::ok && h.contact) e = contact_at(k, r);
        if (e != TableError::ok) return e;
      }
    for (std::uint32_t k = 0; k + 1 < h.knot_count; ++k)
      for (int r = 0; r < h.robots; ++r) {
        const TableError e = joint_steps(k, r);
        if (e != TableError::ok) return e;
      }
    return TableError::ok;
  }

 private:
  TableError found(TableError e, SignalKind s, std::uint32_t knot, int robot, int component) {
    where_ = {s, static_cast<std::uint8_t>(robot), static_cast<std::uint8_t>(component), view_.knot_sample(knot)};
    return e;
  }

  TableError joints_at(std::uint32_t k, int r) {
    for (int j = 0; j < kJoints; ++j) {
      const JointEnvelope& lim = envelope_.joints[r][j];
      const std::int32_t q = view_.raw(k, r, kJointSignal, 0, j);
      if (q < lim.q_min || q > lim.q_max)
        return found(TableError::joint_out_of_range, SignalKind::joint_position, k, r, j);
      if (distance(view_.raw(k, r, kJointSignal, 1, j), 0) > lim.qd_max)
        return found(TableError::velocity_over_limit, SignalKind::joint_position, k, r, j);
      if (distance(view_.raw(k, r, kJointSignal, 2, j), 0) > lim.qdd_max)
        return found(TableError::acceleration_over_limit, SignalKind::joint_position, k, r, j);
    }
    return TableError::ok;
  }

  // |Δq| ≤ q̇_max h and |Δq̇| ≤ q̈_max h over a knot interval h = m T (m samples), in integers: q in
  // Q6.25 and q̇ in Q7.24 differ by one fraction bit, q̇ and q̈ (Q13.18) by six; T in µs.
  TableError joint_steps(std::uint32_t k, int r) {
    const std::int64_t h_us = std::int64_t{view_.knot_sample(k + 1) - view_.knot_sample(k)} * view_.header().period_us;
    for (int j = 0; j < kJoints; ++j) {
      const JointEnvelope& lim = envelope_.joints[r][j];
      const std::int64_t dq = distance(view_.raw(k + 1, r, kJointSignal, 0, j), view_.raw(k, r, kJointSignal, 0, j));
      const std::int64_t dqd = distance(view_.raw(k + 1, r, kJointSignal, 1, j), view_.raw(k, r, kJointSignal, 1, j));
      if (dq * 1000000 > std::int64_t{lim.qd_max} * 2 * h_us + kContinuityToleranceLsb * 1000000 ||
          dqd * 1000000 > std::int64_t{lim.qdd_max} * 64 * h_us + kContinuityToleranceLsb * 1000000)
        return found(TableError::discontinuous, SignalKind::joint_position, k + 1, r, j);
    }
    return TableError::ok;
  }

  TableError tool_at(std::uint32_t k, int r) {
    const ToolEnvelope& lim = envelope_.tools[r];
    const std::int32_t position_bounds[3] = {lim.reach, lim.speed, lim.acceleration};
    const std::int32_t angular_bounds[2] = {lim.angular_speed, lim.angular_acceleration};
    for (int c = 0; c < 3; ++c) {
      for (int o = 0; o < 3; ++o)
        if (distance(view_.raw(k, r, kToolPositionSignal, o, c), 0) > position_bounds[o])
          return found(TableError::tool_beyond_reach, SignalKind::tool_position, k, r, c);
      for (int o = 0; o < 2; ++o)
        if (distance(view_.raw(k, r, kAngularVelocitySignal, o, c), 0) > angular_bounds[o])
          return found(TableError::tool_beyond_reach, SignalKind::tool_angular_velocity, k, r, c);
    }
    return TableError::ok;
  }

  TableError rotation_at(std::uint32_t k, int r) {
    for (int c = 0; c < 9; ++c)
      if (distance(view_.raw(k, r, kRotationSignal, 0, c), 0) > kUnitQ30 + kRotationToleranceLsb)
        return found(TableError::not_a_rotation, SignalKind::tool_rotation, k, r, c);
    return TableError::ok;
  }

  TableError contact_at(std::uint32_t k, int r) {
    const std::int32_t f = view_.raw(k, r, kForceSignal, 0, 0);
    if (f < envelope_.normal_force_min || f > envelope_.normal_force_max)
      return found(TableError::force_outside_band, SignalKind::normal_force, k, r, 0);
    if (distance(view_.raw(k, r, kPenetrationOffsetSignal, 0, 0), 0) > envelope_.penetration_offset_max)
      return found(TableError::penetration_out_of_range, SignalKind::penetration_offset, k, r, 0);
    for (int j = 0; j < kJoints; ++j) {
      const JointEnvelope& lim = envelope_.joints[r][j];
      if (distance(view_.raw(k, r, kGearDeflectionSignal, 0, j), 0) > lim.deflection_max ||
          distance(view_.raw(k, r, kGearDeflectionSignal, 1, j), 0) > lim.qd_max)
        return found(TableError::deflection_out_of_range, SignalKind::gear_deflection, k, r, j);
    }
    for (int c = 0; c < 3; ++c) {
      if (view_.raw(k, r, kInverseRootMassSignal, 0, c) <= 0)
        return found(TableError::not_positive, SignalKind::inverse_root_mass, k, r, c);
      if (view_.raw(k, r, kInverseRootInertiaSignal, 0, c) <= 0)
        return found(TableError::not_positive, SignalKind::inverse_root_inertia, k, r, c);
    }
    return TableError::ok;
  }

  const TableView& view_;
  const TableEnvelope& envelope_;
  TableFinding& where_;
};

}  // namespace

TableError check_table_values(const TableView& view, const TableEnvelope& envelope, TableFinding& where) {
  where = TableFinding{};
  if (!view.is_open()) return TableError::too_short;
  return Checker(view, envelope, where).run();
}

}  // namespace cograsp::tables
