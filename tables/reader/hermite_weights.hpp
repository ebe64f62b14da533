// Two-point Hermite basis on the unit interval, written once for the firmware's fixed point and for
// double (the table compiler's model of the reader). With n orders f, f', ..., f^(n-1) known at both
// ends (derivatives taken in τ, that is scaled by h^i), the interpolant of degree 2n-1 is
//     p(τ) = Σ_i f^(i)(0) A_{n,i}(τ) + Σ_i f^(i)(1) (-1)^i A_{n,i}(1-τ)  with
//     A_{n,i}(τ) = τ^i / i! · (1-τ)^n · Σ_{k=0}^{n-1-i} C(n-1+k, k) τ^k.
// All weights are computed every cycle (constant time); |A| <= 1, held in Q1.30 in fixed point.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/num/fixed.hpp"
#include "firmware/num/scalar.hpp"
#include "tables/format/table_format.hpp"

namespace cograsp::tables {

// [n-1][i]: the weight of the i-th scaled derivative at the left knot and at the right knot, the
// sign (-1)^i included.
template <class Unit>
struct HermiteBasis {
  Unit left[kMaxOrders][kMaxOrders];
  Unit right[kMaxOrders][kMaxOrders];
};

namespace detail {

constexpr int binomial(int n, int k) {
  int r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// C(n-1+k, k) for n <= kMaxOrders, in the representation of the basis' inner sums (at most 35).
template <class Sum>
consteval std::array<std::array<Sum, kMaxOrders>, 2 * kMaxOrders> binomials() {
  std::array<std::array<Sum, kMaxOrders>, 2 * kMaxOrders> c{};
  for (int m = 0; m < 2 * kMaxOrders; ++m)
    for (int k = 0; k < kMaxOrders; ++k) c[m][k] = num::constant<Sum>(k <= m ? binomial(m, k) : 0);
  return c;
}

// A_{n,i}(t) for n = 1..kMaxOrders, i < n (0 beyond), with u = 1 - t.
template <class Unit, class Sum>
void basis(Unit t, Unit u, Unit (&out)[kMaxOrders][kMaxOrders]) {
  static constexpr auto kBinomial = binomials<Sum>();
  static constexpr Unit kInverseFactorial[kMaxOrders] = {num::constant<Unit>(1.0), num::constant<Unit>(1.0),
                                                         num::constant<Unit>(0.5), num::constant<Unit>(1.0 / 6)};
  Unit t_pow[kMaxOrders], u_pow[kMaxOrders + 1];
  t_pow[0] = num::constant<Unit>(1.0);
  u_pow[0] = num::constant<Unit>(1.0);
  for (int i = 1; i < kMaxOrders; ++i) t_pow[i] = num::narrow<Unit>(t_pow[i - 1] * t);
  for (int i = 1; i <= kMaxOrders; ++i) u_pow[i] = num::narrow<Unit>(u_pow[i - 1] * u);
  for (int n = 1; n <= kMaxOrders; ++n)
    for (int i = 0; i < kMaxOrders; ++i) {
      Sum s = num::constant<Sum>(0.0);
      for (int k = n - 1 - i; k >= 0; --k) s = num::narrow<Sum>(s * t) + kBinomial[n - 1 + k][k];
      const Unit lead = num::narrow<Unit>(num::narrow<Unit>(t_pow[i] * kInverseFactorial[i]) * u_pow[n]);
      out[n - 1][i] = i < n ? num::narrow<Unit>(lead * s) : num::constant<Unit>(0.0);
    }
}

}  // namespace detail

// The basis at τ (0 <= τ <= 1). Unit: τ, 1-τ, their powers and the weights (Q1.30 in fixed point);
// Sum: the inner sums Σ C(n-1+k, k) τ^k <= 35 (Q6.25).
template <class Unit, class Sum>
HermiteBasis<Unit> hermite_basis(Unit tau) {
  HermiteBasis<Unit> w{};
  detail::basis<Unit, Sum>(tau, num::constant<Unit>(1.0) - tau, w.left);
  detail::basis<Unit, Sum>(num::constant<Unit>(1.0) - tau, tau, w.right);
  for (int n = 0; n < kMaxOrders; ++n)
    for (int i = 1; i < kMaxOrders; i += 2) w.right[n][i] = -w.right[n][i];  // (-1)^i; |w| < 2^30
  return w;
}

// The firmware's weights in Q1.30: tau in Q1.30, 0 <= tau <= 1.
using HermiteWeights = HermiteBasis<num::Fixed<30>>;
HermiteWeights hermite_weights(num::Fixed<30> tau);

}  // namespace cograsp::tables
