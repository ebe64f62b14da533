#include "planner_host/planner/segment_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cograsp::planner {

bool segment_feasible(const Problem& p, int k, int n, const Segment& seg, bool jerk) {
  const double h = p.h();
  const int last = n * p.N_ch;
  for (int c = last; c >= 1; --c) {  // the end first: most segments fail there
    const ZState zs = seg.at(c * h / p.N_ch);
    if (!(zs.z > 0) && !(c == last && seg.shape() == Segment::Shape::stop)) return false;
    if (!p.feasible(p.samples[k * p.N_ch + c], zs.z, zs.dz, zs.ddz, jerk && std::isfinite(zs.ddz))) return false;
  }
  // The jerk (with the terms in ṡ and s̈ of a curved path) is largest where the path jerk jumps,
  // which may lie between checkpoints: both sides of it, with the nearest checkpoint's coefficients.
  std::array<double, 5> jumps{};
  for (int i = 0, count = seg.jumps(jumps); i < count; ++i) {
    const double s1 = jumps[static_cast<std::size_t>(i)];
    const int c1 = std::clamp(static_cast<int>(std::lround(s1 / (h / p.N_ch))), 0, last);
    for (const double side : {s1, s1 * (1 + 1e-12) + 1e-15}) {
      // A final jerk phase shorter than the rounding of σ (large jerk limits): its far side is the
      // rest point, whose jerk the check below takes.
      if (!(side < seg.length())) continue;
      const ZState zs = seg.at(side);
      if (!p.feasible(p.samples[k * p.N_ch + c1], zs.z, zs.dz, zs.ddz, jerk)) return false;
    }
  }
  if (jerk && seg.shape() != Segment::Shape::polynomial) {
    const bool at_end = seg.shape() == Segment::Shape::stop;
    const Sample& x = p.samples[k * p.N_ch + (at_end ? last : 0)];
    const double sj = std::abs(seg.path_jerk(at_end ? seg.length() : 0.0));
    for (int j = 0; j < p.n_joints; ++j)
      if (std::abs(x.joints[j].dq) * sj > p.limits[j].jerk) return false;
  }
  return true;
}

}  // namespace cograsp::planner
