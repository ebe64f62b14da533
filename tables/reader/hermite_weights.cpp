#include "tables/reader/hermite_weights.hpp"

#include "firmware/num/scalar.hpp"

namespace cograsp::tables {
namespace {

using Unit = num::Fixed<30>;  // τ, 1-τ, their powers, the weights
using Sum = num::Fixed<25>;   // Σ C(n-1+k, k) τ^k <= 35 for n = 4

constexpr Unit kInverseFactorial[kMaxOrders] = {num::fixed_constant<30>(1.0), num::fixed_constant<30>(1.0),
                                                num::fixed_constant<30>(0.5), num::fixed_constant<30>(1.0 / 6)};

constexpr int binomial(int n, int k) {
  int r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// A_{n,i}(t) for n = 1..4, i < n, with u = 1 - t.
void basis(Unit t, Unit u, std::int32_t (&out)[kMaxOrders][kMaxOrders]) {
  Unit t_pow[kMaxOrders], u_pow[kMaxOrders + 1];
  t_pow[0] = num::fixed_constant<30>(1.0);
  u_pow[0] = num::fixed_constant<30>(1.0);
  for (int i = 1; i < kMaxOrders; ++i) t_pow[i] = num::narrow<Unit>(t_pow[i - 1] * t);
  for (int i = 1; i <= kMaxOrders; ++i) u_pow[i] = num::narrow<Unit>(u_pow[i - 1] * u);
  for (int n = 1; n <= kMaxOrders; ++n)
    for (int i = 0; i < kMaxOrders; ++i) {
      Sum s = Sum::from_raw(0);
      for (int k = n - 1 - i; k >= 0; --k) s = num::narrow<Sum>(s * t) + Sum::from_raw(binomial(n - 1 + k, k) << 25);
      const Unit lead = num::narrow<Unit>(num::narrow<Unit>(t_pow[i] * kInverseFactorial[i]) * u_pow[n]);
      out[n - 1][i] = i < n ? num::narrow<Unit>(lead * s).raw : 0;
    }
}

}  // namespace

HermiteWeights hermite_weights(num::Fixed<30> tau) {
  const Unit one = num::fixed_constant<30>(1.0);
  const Unit u = one - tau;
  HermiteWeights w{};
  basis(tau, u, w.left);
  basis(u, tau, w.right);
  for (int n = 0; n < kMaxOrders; ++n)
    for (int i = 1; i < kMaxOrders; i += 2) w.right[n][i] = -w.right[n][i];  // (-1)^i; |w| < 2^30
  return w;
}

}  // namespace cograsp::tables
