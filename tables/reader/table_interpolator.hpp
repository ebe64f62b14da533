// Evaluates an open table at a controller sample, in fixed point and in constant time: the knot
// interval by a binary search of fixed length, its phase by two divisions, the Hermite basis of the
// phase (hermite_weights.hpp), from it each term's weight with its power of the knot interval h and
// its change of format, then for every signal component and output order the interpolant of
// orders k..K-1 as one sum of products.
// Beyond the last sample the reference holds the final state (at rest).
#pragma once

#include <cstdint>

#include "tables/reader/reference.hpp"
#include "tables/reader/table_view.hpp"

namespace cograsp::tables {

// h^i / 2 = mantissa · 2^-exponent for a knot gap h and a power i >= 1.
struct GapPower {
  std::int32_t mantissa = 0;  // 2^29 ... 2^30
  int exponent = 0;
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
  GapPower gap_power_[kMaxKnotGap + 1][kMaxOrders]{};  // [gap in samples][power i]
};

}  // namespace cograsp::tables
