#include "sim/campaign/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace cograsp::campaign {
namespace {

nlohmann::json fraction(std::uint64_t k, std::uint64_t n) {
  const auto [lo, hi] = wilson_interval(k, n);
  return {
      {"count", k}, {"fraction", n ? static_cast<double>(k) / static_cast<double>(n) : 0.0}, {"wilson95", {lo, hi}}};
}

// The run with the most extreme finite value of `measure` (largest, or smallest when `lowest`).
nlohmann::json worst(const std::vector<RunRow>& rows, const std::function<double(const RunRow&)>& measure,
                     bool lowest) {
  const RunRow* w = nullptr;
  for (const RunRow& r : rows) {
    const double v = measure(r);
    if (!std::isfinite(v)) continue;
    if (!w || (lowest ? v < measure(*w) : v > measure(*w))) w = &r;
  }
  if (!w) return nullptr;
  return {{"run", w->draw.run},
          {"value", measure(*w)},
          {"error_seed", w->draw.error_seed},
          {"noise_seed", w->draw.noise_seed},
          {"held", w->held}};
}

// Pearson's correlation of each drawn quantity with failure (1: did not hold), strongest first;
// null where either does not vary.
nlohmann::json failure_correlations(const Campaign& c) {
  const std::vector<std::string> names = c.uncertainties.columns();
  const double n = static_cast<double>(c.rows.size());
  std::vector<std::pair<double, std::string>> found;
  for (std::size_t p = 0; p < names.size(); ++p) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, lo = INFINITY, hi = -INFINITY;
    for (const RunRow& r : c.rows) {
      const double x = r.draw.values[p], y = r.held ? 0.0 : 1.0;
      sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    // A fixed quantity's sums leave a rounding residue in vx: its range says it does not vary.
    const double corr = lo < hi && vx > 0 && vy > 0 ? (sxy - sx * sy / n) / std::sqrt(vx * vy) : NAN;
    found.emplace_back(corr, names[p]);
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    const double x = std::isnan(a.first) ? -1 : std::abs(a.first), y = std::isnan(b.first) ? -1 : std::abs(b.first);
    return x > y;
  });
  nlohmann::json flat = nlohmann::json::array();
  for (const auto& [corr, name] : found)
    flat.push_back(
        {{"parameter", name}, {"correlation", std::isnan(corr) ? nlohmann::json(nullptr) : nlohmann::json(corr)}});
  return flat;
}

}  // namespace

std::pair<double, double> wilson_interval(std::uint64_t k, std::uint64_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, N = static_cast<double>(n), p = static_cast<double>(k) / N;
  const double d = 1 + z * z / N;
  const double centre = (p + z * z / (2 * N)) / d;
  const double half = z / d * std::sqrt(p * (1 - p) / N + z * z / (4 * N * N));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

nlohmann::json campaign_summary(const Campaign& c) {
  const std::uint64_t n = c.rows.size();
  std::uint64_t held = 0, in_band = 0;
  std::map<std::string, std::uint64_t> faults;
  for (const RunRow& r : c.rows) {
    held += r.held, in_band += r.in_band;
    if (!r.held) ++faults[r.fault + " (" + r.final_mode + ")"];
  }
  const auto fmin = [](const RunRow& r) { return std::min(r.fN_min[0], r.fN_min[1]); };
  const auto fmax = [](const RunRow& r) { return std::max(r.fN_max[0], r.fN_max[1]); };
  return {
      {"campaign", c.identity},
      {"runs", n},
      {"held", fraction(held, n)},
      {"in_band", fraction(in_band, n)},
      {"not_held_by_reason", faults},
      {"worst",
       {{"fN_min_N", worst(c.rows, fmin, true)},
        {"fN_max_N", worst(c.rows, fmax, false)},
        {"fN_out_of_band_s", worst(
                                 c.rows, [](const RunRow& r) { return r.out_of_band_s; }, false)},
        {"slip_max_m", worst(
                           c.rows, [](const RunRow& r) { return r.slip_max_m; }, false)},
        {"object_pose_error_max_m", worst(
                                        c.rows, [](const RunRow& r) { return r.object_pose_error_max_m; }, false)}}},
      {"failures_correlate_with", failure_correlations(c)}};
}

}  // namespace cograsp::campaign
