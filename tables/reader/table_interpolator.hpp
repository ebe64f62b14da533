// Evaluates an open table at a controller sample, in fixed point and in constant time: the knot
// interval by one division, the Hermite basis of its phase (hermite_weights.hpp), from it each
// term's weight with its power of the knot interval h and its change of format, then for every
// signal component and output order the interpolant of orders k..K-1 as one sum of products.
// Beyond the last sample the reference holds the final state (at rest).
#pragma once

#include <cstdint>

#include "tables/reader/reference.hpp"
#include "tables/reader/table_view.hpp"

namespace cograsp::tables {

// A term's weight is its Hermite basis value (Q1.30) times pre_scale · mantissa · 2^-(32 + shift).
struct TermFactor {
  std::int32_t mantissa = 0;   // 2^29 ... 2^30
  std::int32_t pre_scale = 1;  // 1 ... 8, of the basis before the product
  int shift = 0;               // of the product's high word
  std::int32_t round = 0;      // 2^(shift - 1), or 0
};

class TableInterpolator {
 public:
  // The view must outlive the interpolator. A closed view (a refused table) gives the zero
  // reference at every sample, in bounded time, so that a refused controller can still run.
  explicit TableInterpolator(const TableView& view);

  const TableView& view() const { return *view_; }

  std::uint32_t sample_count() const { return view_->header().sample_count; }

  // out[r] for every robot r of the table; of a closed view, kMaxRobots zero references. The
  // controller's reference: the joint signals (q_d, q'_d, q''_d), which the cycle does not read,
  // are left zero.
  void at(std::uint32_t sample, RobotReference* out) const { read(sample, false, out); }
  // The same with the joint signals: the start configuration and the compiler's check.
  void at_with_joints(std::uint32_t sample, RobotReference* out) const { read(sample, true, out); }

 private:
  void read(std::uint32_t sample, bool joints, RobotReference* out) const;

  const TableView* view_;
  std::int32_t tau_[kMaxKnotSpacing + 1]{};                        // phase j / spacing in Q1.30
  TermFactor factor_[kSignalsPerRobot][kMaxOrders][kMaxOrders]{};  // [signal][output order k][term i]
};

}  // namespace cograsp::tables
