// An interval of one scalar (z' in the reachability analysis, an end value z in DP3's cubic fan) and
// its intersection with the set where an affine function lies within bounds.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace cograsp::planner {

struct Interval {
  double lo, hi;  // empty when lo > hi
  bool empty() const { return !(lo <= hi); }
};

// Intersects I with {u : lo_b <= k u + m <= hi_b}. A slope of magnitude below `flat` counts as zero;
// m is then allowed `slack` beyond the bounds.
inline void clip_linear(Interval& I, double k, double m, double lo_b, double hi_b, double flat = 0, double slack = 0) {
  if (std::abs(k) <= flat) {
    if (m < lo_b - slack || m > hi_b + slack) I = {1, -1};
    return;
  }
  double a = (lo_b - m) / k, b = (hi_b - m) / k;
  if (a > b) std::swap(a, b);
  I.lo = std::max(I.lo, a);
  I.hi = std::min(I.hi, b);
}

}  // namespace cograsp::planner
