#include "tables/compiler/knot_choice.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cograsp::tables {
namespace {

// The two-point Hermite basis A_{n,i}(τ) of table-format.md, in double, for n <= kMaxOrders.
double hermite_basis(int n, int i, double tau) {
  static constexpr double kBinomial[2 * kMaxOrders][2 * kMaxOrders] = {{1},
                                                                       {1, 1},
                                                                       {1, 2, 1},
                                                                       {1, 3, 3, 1},
                                                                       {1, 4, 6, 4, 1},
                                                                       {1, 5, 10, 10, 5, 1},
                                                                       {1, 6, 15, 20, 15, 6, 1},
                                                                       {1, 7, 21, 35, 35, 21, 7, 1}};
  double sum = 0, tau_l = 1;
  for (int l = 0; l <= n - 1 - i; ++l, tau_l *= tau) sum += kBinomial[n - 1 + l][l] * tau_l;
  double factorial = 1, tau_i = 1;
  for (int p = 1; p <= i; ++p) factorial *= p, tau_i *= tau;
  return tau_i / factorial * std::pow(1 - tau, n) * sum;
}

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
    double wl[kMaxOrders + 1][kMaxOrders], wr[kMaxOrders + 1][kMaxOrders];  // [n][i], h^i included
    for (int n = 1; n <= kMaxOrders; ++n)
      for (int i = 0; i < n; ++i)
        wl[n][i] = std::pow(h, i) * hermite_basis(n, i, tau), wr[n][i] = std::pow(-h, i) * hermite_basis(n, i, 1 - tau);
    for (int r = 0; r < sig.robots; ++r)
      for (int s = 0; s < signals_per_robot(sig.contact); ++s) {
        const SignalSpec& sp = kSignalSpecs[static_cast<std::size_t>(s)];
        const int K = stored_orders(sp, extra);
        for (int k = 0; k < sp.outputs; ++k)
          for (int c = 0; c < sp.components; ++c) {
            const int n = K - k;
            double p = 0;
            for (int i = 0; i < n; ++i) p += left[r][s][k + i][c] * wl[n][i] + right[r][s][k + i][c] * wr[n][i];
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
