#include "planner_host/planner/segment_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cograsp::planner {
namespace {

// Every joint's jerk (with the terms in ṡ and s̈ of a curved path) within its limit.
bool jerk_holds(const Problem& p, const Sample& x, const ZState& s) {
  const double rz = std::sqrt(s.z);
  for (int j = 0; j < p.n_joints; ++j)
    if (!(std::abs(x.joints[j].jerk_over_rz(s.z, s.dz, s.ddz) * rz) <= p.limits[j].jerk)) return false;
  return true;
}

}  // namespace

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
    const Sample& rest = p.samples[k * p.N_ch + (at_end ? last : 0)];
    const double sj = std::abs(seg.path_jerk(at_end ? seg.length() : 0.0));
    for (int j = 0; j < p.n_joints; ++j)
      if (std::abs(rest.joints[j].dq) * sj > p.limits[j].jerk) return false;
    // Between a rest point and the checkpoint next to it the jerk's terms in ṡ and s̈ may take a
    // joint's jerk beyond what both ends show (a smooth stop's path jerk grows towards rest): the
    // joints' jerk at seven points evenly in time there, with the rest sample's coefficients.
    const double t_a = at_end ? seg.time_to(seg.length() - h / p.N_ch) : 0.0;
    const double t_b = at_end ? seg.duration() : seg.time_to(h / p.N_ch);
    for (int i = 1; i <= 7; ++i)
      if (!jerk_holds(p, rest, seg.at(seg.sigma_at_time(t_a + (t_b - t_a) * i / 8)))) return false;
  }
  return true;
}

}  // namespace cograsp::planner
