#include "tables/compiler/knot_choice.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "firmware/num/scalar_double.hpp"
#include "tables/reader/hermite_weights.hpp"

namespace cograsp::tables {
namespace {

using KnotValues = std::array<RobotSample, kMaxRobots>;

// A knot's values as the table stores them (rounded to their formats), every robot.
KnotValues stored_knot(const PlanSignals& sig, std::size_t at) {
  KnotValues v{};
  for (int r = 0; r < sig.robots; ++r)
    for (int s = 0; s < signals_per_robot(sig.contact); ++s)
      for (int o = 0; o < kMaxOrders; ++o) {
        const double scale = std::ldexp(1.0, kSignalSpecs[static_cast<std::size_t>(s)].frac_bits[o]);
        for (int c = 0; c < 9; ++c) v[r][s][o][c] = std::nearbyint(sig.samples[at][r][s][o][c] * scale) / scale;
      }
  return v;
}

// Whether the Hermite interpolant of the stored values of knots a and a + g meets `margin` times
// every tolerance at the samples between them: the compiler's model of the firmware's
// interpolation, which the firmware's own is then held against.
bool gap_fits(const PlanSignals& sig, int extra, const Tolerances& tol, double margin, std::size_t a,
              const KnotValues& left, std::uint32_t g) {
  const double h = g * sig.period_us * 1e-6;
  const KnotValues right = stored_knot(sig, a + g);
  for (std::uint32_t step = 0; step + 1 < g; ++step) {
    const std::uint32_t j = (g / 2 + step) % (g - 1) + 1;  // the middle first, where errors peak
    const double tau = static_cast<double>(j) / g;
    HermiteBasis<double> w = hermite_basis<double, double>(tau);  // the reader's own, in double
    for (int n = 0; n < kMaxOrders; ++n)
      for (int i = 1; i < kMaxOrders; ++i) w.left[n][i] *= std::pow(h, i), w.right[n][i] *= std::pow(h, i);
    for (int r = 0; r < sig.robots; ++r)
      for (int s = 0; s < signals_per_robot(sig.contact); ++s) {
        const SignalSpec& sp = kSignalSpecs[static_cast<std::size_t>(s)];
        const int K = stored_orders(sp, extra);
        for (int k = 0; k < sp.outputs; ++k)
          for (int c = 0; c < sp.components; ++c) {
            const int n = K - k;
            double p = 0;
            for (int i = 0; i < n; ++i)
              p += left[r][s][k + i][c] * w.left[n - 1][i] + right[r][s][k + i][c] * w.right[n - 1][i];
            if (std::abs(p - sig.samples[a + j][r][s][k][c]) > margin * tol.limit[s][k]) return false;
          }
      }
  }
  return true;
}

}  // namespace

TableLayout choose_knots(const PlanSignals& sig, int extra, const Tolerances& tol, double margin,
                         std::uint32_t max_gap) {
  TableLayout l{{0}, extra};
  const std::size_t last = sig.plan_samples - 1;
  while (l.knots.back() < last) {
    const std::size_t a = l.knots.back();
    const KnotValues left = stored_knot(sig, a);
    std::uint32_t g = static_cast<std::uint32_t>(std::min<std::size_t>(max_gap, last - a));
    while (g > 1 && !gap_fits(sig, extra, tol, margin, a, left, g)) --g;
    l.knots.push_back(static_cast<std::uint32_t>(a + g));
  }
  return l;
}

}  // namespace cograsp::tables
