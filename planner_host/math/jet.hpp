// Truncated Taylor series in one variable (the path parameter s): x(s0 + e) = Σ_k c[k] e^k, k <= N.
//
// The generic robot model instantiated with Jet gives the Taylor coefficients of the tool pose
// along a joint path, from which the inverse kinematics takes q', q'', q''' exactly (to rounding),
// and the object path gives r_S', ω_S' and the rest the same way. The k-th derivative is k! c[k].
#pragma once

#include <array>
#include <cmath>

#include "firmware/num/scalar.hpp"

namespace cograsp::math {

template <int N>
struct Jet {
  std::array<double, N + 1> c{};

  static Jet constant(double v) {
    Jet j;
    j.c[0] = v;
    return j;
  }
  // s0 + e: the variable itself, with value v.
  static Jet variable(double v) {
    Jet j;
    j.c[0] = v;
    if constexpr (N >= 1) j.c[1] = 1.0;
    return j;
  }
  double value() const { return c[0]; }
  // The k-th derivative at the expansion point.
  double derivative(int k) const {
    double f = 1;
    for (int i = 2; i <= k; ++i) f *= i;
    return f * c[k];
  }
};

template <int N>
Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] + b.c[k];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] - b.c[k];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = -a.c[k];
  return r;
}
template <int N>
Jet<N>& operator+=(Jet<N>& a, const Jet<N>& b) {
  return a = a + b;
}
template <int N>
Jet<N>& operator-=(Jet<N>& a, const Jet<N>& b) {
  return a = a - b;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i <= k; ++i) r.c[k] += a.c[i] * b.c[k - i];
  return r;
}
template <int N>
Jet<N> operator*(double s, const Jet<N>& a) {
  Jet<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = s * a.c[k];
  return r;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  // r b = a, order by order.
  Jet<N> r;
  for (int k = 0; k <= N; ++k) {
    double s = a.c[k];
    for (int i = 1; i <= k; ++i) s -= b.c[i] * r.c[k - i];
    r.c[k] = s / b.c[0];
  }
  return r;
}
template <int N>
bool operator<(const Jet<N>& a, const Jet<N>& b) {
  return a.c[0] < b.c[0];
}
template <int N>
bool operator>(const Jet<N>& a, const Jet<N>& b) {
  return a.c[0] > b.c[0];
}

// sin and cos together: s' = c x', c' = -s x', order by order.
template <int N>
void sin_cos(const Jet<N>& x, Jet<N>& s, Jet<N>& co) {
  s = Jet<N>{};
  co = Jet<N>{};
  s.c[0] = std::sin(x.c[0]);
  co.c[0] = std::cos(x.c[0]);
  for (int k = 1; k <= N; ++k) {
    double ds = 0, dc = 0;
    for (int i = 1; i <= k; ++i) {
      ds += i * x.c[i] * co.c[k - i];
      dc -= i * x.c[i] * s.c[k - i];
    }
    s.c[k] = ds / k;
    co.c[k] = dc / k;
  }
}

// sqrt for a positive value: r^2 = x.
template <int N>
Jet<N> sqrt(const Jet<N>& x) {
  Jet<N> r;
  r.c[0] = std::sqrt(x.c[0]);
  for (int k = 1; k <= N; ++k) {
    double s = x.c[k];
    for (int i = 1; i < k; ++i) s -= r.c[i] * r.c[k - i];
    r.c[k] = s / (2 * r.c[0]);
  }
  return r;
}

// The series one order lower of the derivative d/ds.
template <int N>
Jet<N - 1> derivative(const Jet<N>& x) {
  Jet<N - 1> r;
  for (int k = 0; k < N; ++k) r.c[k] = (k + 1) * x.c[k + 1];
  return r;
}

}  // namespace cograsp::math

namespace cograsp::num {

template <int N>
struct Narrow<math::Jet<N>, math::Jet<N>> {
  static math::Jet<N> apply(const math::Jet<N>& x) { return x; }
};

template <int N>
struct ScalarOps<math::Jet<N>> {
  using J = math::Jet<N>;
  template <class Out>
  static SinCos<Out> sin_cos(const J& a) {
    SinCos<Out> r;
    math::sin_cos(a, r.sin, r.cos);
    return r;
  }
  static J half(const J& x) { return 0.5 * x; }
  static J select(bool c, const J& a, const J& b) { return c ? a : b; }
  static int sign(const J& x) { return (x.c[0] > 0) - (x.c[0] < 0); }
  static J zero() { return J{}; }
  static J one() { return J::constant(1.0); }
  static J div(const J& a, const J& b) { return a / b; }
};

}  // namespace cograsp::num
