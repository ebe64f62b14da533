// Evaluates an open table at a controller sample, in fixed point and in constant time: the knot
// interval by one division, the Hermite weights of its phase, then for every signal component and
// output order the interpolant of orders k..K-1 (hermite_weights.hpp). The stored derivatives are
// scaled by powers of the knot interval h on the way, each step rounded into the next lower order's
// format. Beyond the last sample the reference holds the final state (at rest).
#pragma once

#include <cstdint>

#include "tables/reader/reference.hpp"
#include "tables/reader/table_view.hpp"

namespace cograsp::tables {

// h = mantissa · 2^-shift seconds, mantissa in [2^30, 2^31]: 31 significant bits at any h.
struct TimeStep {
  std::int64_t mantissa = 0;
  int shift = 0;
};

class TableInterpolator {
 public:
  // The view must outlive the interpolator. A closed view (a refused table) gives the zero
  // reference at every sample, in bounded time, so that a refused controller can still run.
  explicit TableInterpolator(const TableView& view);

  const TableView& view() const { return *view_; }

  std::uint32_t sample_count() const { return view_->header().sample_count; }

  // out[r] for every robot r of the table; of a closed view, kMaxRobots zero references.
  void at(std::uint32_t sample, RobotReference* out) const;

 private:
  const TableView* view_;
  TimeStep h_;
  std::int32_t tau_[kMaxKnotSpacing + 1]{};  // phase j / spacing in Q1.30
};

}  // namespace cograsp::tables
