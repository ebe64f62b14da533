#include "planner_host/planner/segment.hpp"

#include <algorithm>
#include <numbers>

#include "planner_host/planner/bisect_root.hpp"

namespace cograsp::planner {
namespace {

// 8-point Gauss–Legendre on [0, 1].
constexpr std::array<double, 8> kGaussX{0.019855071751231856, 0.10166676129318664, 0.2372337950418355,
                                        0.4082826787521751,   0.5917173212478249,  0.7627662049581645,
                                        0.8983332387068134,   0.9801449282487681};
constexpr std::array<double, 8> kGaussW{0.05061426814518813, 0.11119051722668724, 0.15685332293894363,
                                        0.18134189168918100, 0.18134189168918100, 0.15685332293894363,
                                        0.11119051722668724, 0.05061426814518813};

// For a stop of duration T: the coefficients p that meet distance h, speed v and acceleration a
// at τ = T (s̈ = -p''(τ) since τ = T - t), and the mismatch of the path jerk p'''(T) there. With
// q_k = p_k T^(k+3) the three conditions are the constant system [1 1 1; 3 4 5; 6 12 20] q =
// (h, v T, -a T²), whose inverse is half of [20 -8 1; -30 14 -2; 12 -6 1]; and p'''(T) =
// (6 q0 + 24 q1 + 60 q2) / T³ = (60 h - 36 v T - 9 a T²) / T³.
double stop_residual(double T, double h, double v, double a, double jerk, std::array<double, 3>& p) {
  const double vT = v * T, aT2 = a * T * T, T3 = T * T * T;
  p = {(10 * h - 4 * vT - 0.5 * aT2) / T3, (-15 * h + 7 * vT + aT2) / (T3 * T),
       (6 * h - 3 * vT - 0.5 * aT2) / (T3 * T * T)};
  return (60 * h - 36 * vT - 9 * aT2) / T3 - jerk;
}

double poly_p(const std::array<double, 3>& p, double t) {
  return ((p[2] * t + p[1]) * t + p[0]) * t * t * t;
}
double poly_dp(const std::array<double, 3>& p, double t) {
  return ((5 * p[2] * t + 4 * p[1]) * t + 3 * p[0]) * t * t;
}
double poly_ddp(const std::array<double, 3>& p, double t) {
  return ((20 * p[2] * t + 12 * p[1]) * t + 6 * p[0]) * t;
}
double poly_dddp(const std::array<double, 3>& p, double t) {
  return (60 * p[2] * t + 24 * p[1]) * t + 6 * p[0];
}

// A cubic z = c0 + c1 σ + c2 σ² + c3 σ³ at σ = x: the value, and with its derivatives.
double cubic_value(const std::array<double, 4>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}
ZState cubic_state(const std::array<double, 4>& c, double x) {
  return {cubic_value(c, x), c[1] + x * (2 * c[2] + x * 3 * c[3]), 2 * c[2] + x * 6 * c[3]};
}

}  // namespace

Segment Segment::cubic(const ZState& f, double z_end, double h) {
  Segment s;
  s.h_ = h;
  s.c_ = {f.z, f.dz, 0.5 * f.ddz, (z_end - f.z - f.dz * h - 0.5 * f.ddz * h * h) / (h * h * h)};
  return s;
}

Segment Segment::start(double z_end, double h, double jerk) {
  Segment s;
  s.shape_ = Shape::start;
  s.h_ = h;
  s.T_ = 3 * h / std::sqrt(z_end);
  s.jerk_ = 6 * h / (s.T_ * s.T_ * s.T_);  // constant jerk over all of h
  s.t1_ = s.T_, s.sigma1_ = h, s.v1_ = std::sqrt(z_end);
  if (!(jerk > s.jerk_)) return s;
  // Jerk j for t1, then acceleration a1 = j t1: z(h) = v1² + 2 a1 (h - σ1) with v1 = j t1²/2 and
  // σ1 = j t1³/6, that is z(h) = 2 j h t1 - j² t1⁴ / 12, increasing and concave in t1 up to σ1 = h
  // (the constant-jerk case). Newton from t1 = 0 then approaches the root from below, never past it.
  const double J = jerk, t_max = std::cbrt(6 * h / J);
  double t1 = 0;
  for (int it = 0; it < 60; ++it) {
    const double f = 2 * J * h * t1 - J * J * t1 * t1 * t1 * t1 / 12 - z_end, df = 2 * J * h - J * J * t1 * t1 * t1 / 3;
    const double next = std::min(t1 - f / df, t_max);
    if (!(next > t1)) break;
    t1 = next;
  }
  const double a1 = J * t1;
  s.jerk_ = J, s.t1_ = t1, s.v1_ = 0.5 * J * t1 * t1, s.sigma1_ = J * t1 * t1 * t1 / 6;
  s.T_ = t1 + (std::sqrt(std::max(z_end, s.v1_ * s.v1_)) - s.v1_) / a1;
  return s;
}

bool Segment::stop_from(const ZState& entry, Segment& out) const {
  if (cruise_) return cruise_stop(entry, h_, jerk_, p_[2], out);
  return stop(entry, h_, out, final_jerk());
}

int Segment::jumps(std::array<double, 5>& sigma) const {
  int n = 0;
  if (cruise_ || phased_) {
    const JerkPhases ph = phases();
    for (int i = 1; i < ph.phases() && n < 5; ++i) {
      const double x = ph.phase_start_s(i);
      if (x > 0 && x < h_) sigma[n++] = x;
    }
    return n;
  }
  if (shape_ != Shape::polynomial && sigma1_ > 0 && sigma1_ < h_) sigma[n++] = sigma1_;
  return n;
}

namespace {

// ∫_0^x dx / √(c0 + c1 x + c2 x²) for c2 < 0 and z > 0 on [0, x], in closed form.
double quadratic_time(const std::array<double, 4>& c, double x) {
  const double a = c[2], b = c[1], root_d = std::sqrt(b * b - 4 * a * c[0]);
  auto u = [&](double y) { return std::clamp((2 * a * y + b) / root_d, -1.0, 1.0); };
  return (std::asin(u(0)) - std::asin(u(x))) / std::sqrt(-a);
}

// Its inverse: the x reached after time t.
double quadratic_distance(const std::array<double, 4>& c, double t) {
  const double a = c[2], b = c[1], root_d = std::sqrt(b * b - 4 * a * c[0]);
  const double u0 = std::clamp(b / root_d, -1.0, 1.0);
  const double phase = std::max(std::asin(u0) - std::sqrt(-a) * t, -0.5 * std::numbers::pi);
  return (root_d * std::sin(phase) - b) / (2 * a);
}

}  // namespace

bool Segment::bend(double z_end, double boost, Segment& out) const {
  if (shape_ != Shape::start || bent_ || phased_ || cruise_ || !(jerk_ > 0) || !(boost > 1) || !(sigma1_ < h_))
    return false;
  const double a0 = boost * jerk_ * t1_, t1 = a0 / jerk_;
  const double v1 = 0.5 * jerk_ * t1 * t1, sigma1 = jerk_ * t1 * t1 * t1 / 6, rest = h_ - sigma1;
  if (!(rest > 0)) return false;
  const double c2 = (z_end - v1 * v1 - 2 * a0 * rest) / (rest * rest);
  if (!(c2 < 0)) return false;  // concave: z stays above min(v1², z_end) > 0
  Segment s = *this;
  s.bent_ = true;
  s.t1_ = t1, s.v1_ = v1, s.sigma1_ = sigma1;
  s.c_ = {v1 * v1, 2 * a0, c2, 0};
  s.T_ = t1 + quadratic_time(s.c_, rest);
  out = s;
  return true;
}

namespace {

// ∫_0^σ dσ / √z of the cubic z = c0 + c1 σ + c2 σ² + c3 σ³ (8-point Gauss–Legendre).
double cubic_time(const std::array<double, 4>& c, double sigma) {
  double t = 0;
  for (int i = 0; i < 8; ++i) {
    const double x = kGaussX[i] * sigma;
    t += kGaussW[i] / std::sqrt(cubic_value(c, x));
  }
  return t * sigma;
}

// The same where z may come close to zero at σ (a braking stop's cubic ends at the small speed of
// its final jerk phase, and 1/√z is nearly singular there): panels halving towards σ.
double cubic_time_to_slow_end(const std::array<double, 4>& c, double sigma) {
  double t = 0, a = 0;
  for (int k = 1; k <= 24; ++k) {
    const double b = k < 24 ? sigma * (1 - std::ldexp(1.0, -k)) : sigma;
    for (int i = 0; i < 8; ++i) t += kGaussW[i] * (b - a) / std::sqrt(cubic_value(c, a + kGaussX[i] * (b - a)));
    a = b;
  }
  return t;
}

// Braking: the cubic continuing `e` over [0, σa] meets the final jerk phase of duration tb (path
// jerk j, z = (j tb²/2)², z' = -2 j tb at σa = h - j tb³/6) in z'; its coefficient c3 follows from
// that, and the mismatch in z is returned.
double braking_residual(const ZState& e, double h, double j, double tb, std::array<double, 4>& c) {
  const double sa = h - j * tb * tb * tb / 6, vb = 0.5 * j * tb * tb;
  c = {e.z, e.dz, 0.5 * e.ddz, (-2 * j * tb - e.dz - e.ddz * sa) / (3 * sa * sa)};
  return cubic_value(c, sa) - vb * vb;
}

}  // namespace

bool Segment::stop(const ZState& e, double h, Segment& out, double jerk) {
  if (!(e.z > 0)) return false;
  return jerk > 0 ? braking_stop(e, h, jerk, out) : smooth_stop(e, h, out);
}

// Roots of the mismatch over the final phase's duration (up to the whole of h), the fastest whose
// cubic stays above z = 0.
bool Segment::braking_stop(const ZState& e, double h, double jerk, Segment& out) {
  const double tb_max = std::cbrt(6 * h / jerk);
  constexpr int n = 64;
  std::array<double, 4> c{};
  auto residual = [&](double tb) { return braking_residual(e, h, jerk, tb, c); };
  bool found = false;
  double prev_tb = 0, prev_r = residual(0.0);
  for (int i = 1; i < n; ++i) {
    const double tb = tb_max * i / n;
    const double r = residual(tb);
    if ((r > 0) != (prev_r > 0)) {
      const double t_b = bisect_root(residual, prev_tb, tb, prev_r);
      residual(t_b);
      const double sa = h - jerk * t_b * t_b * t_b / 6;
      bool moving = true;
      for (int k = 1; k <= 32 && moving; ++k) {
        const double x = sa * k / 32;
        moving = cubic_value(c, x) > 0;
      }
      if (moving) {
        Segment s;
        s.shape_ = Shape::stop;
        s.h_ = h;
        s.c_ = c;
        s.jerk_ = jerk, s.t1_ = t_b, s.sigma1_ = sa, s.v1_ = 0.5 * jerk * t_b * t_b;
        s.T_ = cubic_time_to_slow_end(c, sa) + t_b;
        if (!found || s.T_ < out.T_) out = s;
        found = true;
      }
    }
    prev_tb = tb, prev_r = r;
  }
  return found;
}

Segment Segment::braking_tail(double sigma0) const {
  Segment t = *this;
  const ZState e = cubic_state(c_, sigma0);
  t.h_ = h_ - sigma0;
  t.sigma1_ = sigma1_ - sigma0;
  t.c_ = {e.z, e.dz, 0.5 * e.ddz, c_[3]};
  t.T_ = cubic_time_to_slow_end(t.c_, t.sigma1_) + t1_;
  return t;
}

// Scan durations around h/v for the first sign change of the jerk mismatch, then bisect; the first
// whose speed stays positive until rest.
bool Segment::smooth_stop(const ZState& e, double h, Segment& out) {
  const double v = std::sqrt(e.z), a = 0.5 * e.dz, entry_jerk = 0.5 * e.ddz * v;
  const double T0 = 0.2 * h / v, T1 = 20 * h / v;
  const int n = 200;
  std::array<double, 3> p{};
  auto residual = [&](double T) { return stop_residual(T, h, v, a, entry_jerk, p); };
  double prev_T = T0, prev_r = residual(T0);
  const double ratio = std::pow(T1 / T0, 1.0 / n);
  for (int i = 1; i <= n; ++i) {
    const double T = prev_T * ratio;
    const double r = residual(T);
    if ((r > 0) != (prev_r > 0)) {
      Segment s;
      s.shape_ = Shape::stop;
      s.h_ = h;
      s.T_ = bisect_root(residual, prev_T, T, prev_r);
      stop_residual(s.T_, h, v, a, entry_jerk, s.p_);
      bool moving = true;  // p'(τ) > 0 on (0, T]
      for (int k = 1; k <= 64 && moving; ++k) moving = poly_dp(s.p_, s.T_ * k / 64) > 0;
      if (moving) {
        out = s;
        return true;
      }
    }
    prev_T = T, prev_r = r;
  }
  return false;
}

double Segment::tau_at(double d) const {
  // p(τ) = d by safeguarded Newton; p increases on [0, T].
  double lo = 0, hi = T_, tau = T_ * std::cbrt(std::clamp(d / h_, 0.0, 1.0));
  for (int it = 0; it < 60; ++it) {
    const double f = poly_p(p_, tau) - d;
    if (std::abs(f) <= 1e-16 * h_) break;
    (f > 0 ? hi : lo) = tau;
    const double dp = poly_dp(p_, tau);
    double next = dp > 0 ? tau - f / dp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    tau = next;
  }
  return tau;
}

ZState Segment::at(double sigma) const {
  switch (shape_) {
    case Shape::polynomial:
      return cubic_state(c_, sigma);
    case Shape::start: {
      if (sigma <= 0) return {0, 0, INFINITY};
      if (cruise_ || phased_) return cruise_state(sigma);
      if (sigma > sigma1_ && bent_) return cubic_state(c_, sigma - sigma1_);
      if (sigma > sigma1_) {  // constant acceleration a1: z' = 2 a1, z'' = 0
        const double a1 = jerk_ * t1_;
        return {v1_ * v1_ + 2 * a1 * (sigma - sigma1_), 2 * a1, 0};
      }
      const double t = std::cbrt(6 * sigma / jerk_);  // time from rest
      const double v = 0.5 * jerk_ * t * t;           // ṡ
      return {v * v, 2 * jerk_ * t, 4 / (t * t)};
    }
    case Shape::stop: {
      const double d = h_ - sigma;
      if (d <= 0) return {0, 0, INFINITY};
      if (cruise_) return cruise_state(sigma);
      if (jerk_ > 0) {  // braking: the cubic, then the final jerk phase
        if (sigma <= sigma1_) return cubic_state(c_, sigma);
        const double tau = std::cbrt(6 * d / jerk_), v = 0.5 * jerk_ * tau * tau;
        return {v * v, -2 * jerk_ * tau, 4 / (tau * tau)};
      }
      const double tau = tau_at(d);
      const double v = poly_dp(p_, tau);  // ṡ, and s̈ = -p'', s⃛ = p''' (τ runs backwards)
      return {v * v, -2 * poly_ddp(p_, tau), 2 * poly_dddp(p_, tau) / v};
    }
  }
  return {};
}

double Segment::path_jerk(double sigma) const {
  if (cruise_ || phased_) {
    const JerkPhases ph = phases();
    return ph.at_time(ph.time_at(std::clamp(sigma, 0.0, h_))).jerk;
  }
  if (shape_ == Shape::start && bent_ && sigma > sigma1_) return c_[2] * std::sqrt(at(sigma).z);  // z''√z/2
  if (shape_ == Shape::start) return sigma <= sigma1_ ? jerk_ : 0.0;
  if (shape_ == Shape::stop && jerk_ > 0) {
    if (sigma > sigma1_) return jerk_;
    // The cubic itself: at() marks rest (σ = h) with an infinite z'', and a final jerk phase shorter
    // than σ's rounding leaves σ₁ = h.
    const ZState z = cubic_state(c_, sigma);
    return 0.5 * z.ddz * std::sqrt(std::max(z.z, 0.0));
  }
  if (shape_ == Shape::stop && jerk_ == 0) return poly_dddp(p_, tau_at(std::max(h_ - sigma, 0.0)));
  const ZState z = at(sigma);
  return 0.5 * z.ddz * std::sqrt(std::max(z.z, 0.0));
}

double Segment::time_to(double sigma) const {
  if (cruise_ || phased_) return phases().time_at(std::clamp(sigma, 0.0, h_));
  if (shape_ == Shape::start) {
    if (sigma <= sigma1_) return std::cbrt(6 * std::max(sigma, 0.0) / jerk_);
    if (bent_) return t1_ + quadratic_time(c_, std::min(sigma, h_) - sigma1_);
    return t1_ + (std::sqrt(at(sigma).z) - v1_) / (jerk_ * t1_);
  }
  if (shape_ == Shape::stop && jerk_ > 0) {
    if (sigma <= sigma1_) return cubic_time_to_slow_end(c_, sigma);
    return T_ - std::cbrt(6 * std::max(h_ - sigma, 0.0) / jerk_);
  }
  if (shape_ == Shape::stop) return T_ - tau_at(std::max(h_ - sigma, 0.0));
  return cubic_time(c_, sigma);
}

double Segment::duration() const {
  return shape_ == Shape::polynomial ? time_to(h_) : T_;
}

double Segment::sigma_at_time(double t) const {
  if (cruise_ || phased_) return std::clamp(phases().at_time(t).s, 0.0, h_);
  if (shape_ == Shape::start) {
    if (t <= t1_) return jerk_ * t * t * t / 6;
    const double dt = t - t1_;
    if (bent_) return std::min(h_, sigma1_ + quadratic_distance(c_, dt));
    return std::min(h_, sigma1_ + v1_ * dt + 0.5 * jerk_ * t1_ * dt * dt);
  }
  if (shape_ == Shape::stop && jerk_ > 0 && t >= T_ - t1_) {
    const double tau = std::clamp(T_ - t, 0.0, t1_);
    return h_ - jerk_ * tau * tau * tau / 6;
  }
  if (shape_ == Shape::stop && jerk_ == 0) return h_ - poly_p(p_, std::clamp(T_ - t, 0.0, T_));
  // Newton on time_to(σ) = t, dσ/dt = √z; safeguarded to [0, h].
  double lo = 0, hi = h_, sigma = h_ * std::clamp(t / duration(), 0.0, 1.0);
  for (int it = 0; it < 60; ++it) {
    const double f = time_to(sigma) - t;
    if (std::abs(f) < 1e-14) break;
    (f > 0 ? hi : lo) = sigma;
    double next = sigma - f * std::sqrt(at(sigma).z);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    sigma = next;
  }
  return sigma;
}

}  // namespace cograsp::planner
