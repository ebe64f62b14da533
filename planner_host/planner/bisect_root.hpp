// The root of a function bracketed by a sign change, by bisection: what the stop and start shapes
// of segment.hpp solve their durations with, after a scan has found the bracket.
#pragma once

namespace cograsp::planner {

// The root of f in [lo, hi], where f(lo) = f_lo and f(hi) has the other sign.
template <class F>
double bisect_root(const F& f, double lo, double hi, double f_lo) {
  for (int it = 0; it < 100 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if ((f_mid > 0) == (f_lo > 0)) {
      lo = mid, f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace cograsp::planner
