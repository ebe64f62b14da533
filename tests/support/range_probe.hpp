// A scalar that stands for one fixed-point quantity while computing in double, and records the
// largest magnitude it ever holds. Instantiating the generic model with ProbeQuantities measures
// every intermediate of every algorithm against the range of its fixed-point format: the check
// behind docs/fixed-point-scaling.md.
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "firmware/model/fixed_quantities.hpp"
#include "firmware/num/scalar.hpp"

namespace cograsp::test {

struct RangeRecord {
  int fraction_bits = 0;
  bool wide = false;
  double max_abs = 0;
  double limit = 0;  // the format's largest magnitude (a bounded format's interval, not 2^(31-F))
  double range() const { return limit; }
  double use() const { return max_abs / range(); }  // fraction of the format's range
};

// Every record in use, by name (filled as the probes are first touched).
inline std::map<std::string, RangeRecord*>& range_records() {
  static std::map<std::string, RangeRecord*> r;
  return r;
}

// One record per quantity (Key = its tag) or per wide format (Key = ProbeWide<F>).
template <class Key>
RangeRecord& record_of(const std::string& name, int bits, bool wide, double limit) {
  static RangeRecord* r = [&] {
    static RangeRecord rec;
    rec.fraction_bits = bits;
    rec.wide = wide;
    rec.limit = limit;
    range_records()[name] = &rec;
    return &rec;
  }();
  return *r;
}

inline void reset_range_records() {
  for (auto& [name, rec] : range_records()) rec->max_abs = 0;
}

template <int F>
struct ProbeWide {
  double v;
  static void note(double x) {
    RangeRecord& r = record_of<ProbeWide>("wide Q" + std::to_string(F), F, true, std::ldexp(1.0, 63 - F));
    r.max_abs = std::max(r.max_abs, std::abs(x));
  }
};

template <class Tag, int F>
struct Probe {
  static constexpr int fraction_bits = F;
  double v;
  static Probe make(double x) {
    RangeRecord& r = record_of<Tag>(Tag::name, F, false, std::ldexp(static_cast<double>(Tag::raw_max), -F));
    r.max_abs = std::max(r.max_abs, std::abs(x));
    return Probe{x};
  }
  friend bool operator<(Probe a, Probe b) { return a.v < b.v; }
  friend bool operator>(Probe a, Probe b) { return a.v > b.v; }
};

template <class T, int F>
Probe<T, F> operator+(Probe<T, F> a, Probe<T, F> b) {
  return Probe<T, F>::make(a.v + b.v);
}
template <class T, int F>
Probe<T, F> operator-(Probe<T, F> a, Probe<T, F> b) {
  return Probe<T, F>::make(a.v - b.v);
}
template <class T, int F>
Probe<T, F> operator-(Probe<T, F> a) {
  return Probe<T, F>{-a.v};
}
template <class T, int F>
Probe<T, F>& operator+=(Probe<T, F>& a, Probe<T, F> b) {
  return a = a + b;
}
template <class TA, int A, class TB, int B>
ProbeWide<A + B> operator*(Probe<TA, A> a, Probe<TB, B> b) {
  ProbeWide<A + B>::note(a.v * b.v);
  return {a.v * b.v};
}
template <int F>
ProbeWide<F> operator+(ProbeWide<F> a, ProbeWide<F> b) {
  ProbeWide<F>::note(a.v + b.v);
  return {a.v + b.v};
}
template <int F>
ProbeWide<F> operator-(ProbeWide<F> a, ProbeWide<F> b) {
  ProbeWide<F>::note(a.v - b.v);
  return {a.v - b.v};
}

#define COGRASP_PROBE(name_, type_)                                                 \
  struct name_##Tag {                                                               \
    static constexpr const char* name = #name_;                                     \
    static constexpr std::int32_t raw_max = model::FixedQuantities::type_::raw_max; \
  };                                                                                \
  using name_ = Probe<name_##Tag, model::FixedQuantities::type_::fraction_bits>;

namespace probe {
COGRASP_PROBE(Real, Real)
COGRASP_PROBE(Angle, Angle)
COGRASP_PROBE(AngularVelocity, AngularVelocity)
COGRASP_PROBE(AngularAcceleration, AngularAcceleration)
COGRASP_PROBE(Length, Length)
COGRASP_PROBE(LinearVelocity, LinearVelocity)
COGRASP_PROBE(LinearAcceleration, LinearAcceleration)
COGRASP_PROBE(Mass, Mass)
COGRASP_PROBE(MassMoment, MassMoment)
COGRASP_PROBE(Inertia, Inertia)
COGRASP_PROBE(AngularMomentum, AngularMomentum)
COGRASP_PROBE(Force, Force)
COGRASP_PROBE(Torque, Torque)
COGRASP_PROBE(Damping, Damping)
COGRASP_PROBE(Ratio, Ratio)
}  // namespace probe
#undef COGRASP_PROBE

struct ProbeQuantities {
  using Real = probe::Real;
  using Angle = probe::Angle;
  using AngularVelocity = probe::AngularVelocity;
  using AngularAcceleration = probe::AngularAcceleration;
  using Length = probe::Length;
  using LinearVelocity = probe::LinearVelocity;
  using LinearAcceleration = probe::LinearAcceleration;
  using Mass = probe::Mass;
  using MassMoment = probe::MassMoment;
  using Inertia = probe::Inertia;
  using AngularMomentum = probe::AngularMomentum;
  using Force = probe::Force;
  using Torque = probe::Torque;
  using Damping = probe::Damping;
  using Ratio = probe::Ratio;
};

}  // namespace cograsp::test

namespace cograsp::num {

template <class T, int F, int W>
struct Narrow<test::Probe<T, F>, test::ProbeWide<W>> {
  static test::Probe<T, F> apply(test::ProbeWide<W> x) { return test::Probe<T, F>::make(x.v); }
};

template <class T, int F, class U, int G>
struct Narrow<test::Probe<T, F>, test::Probe<U, G>> {
  static test::Probe<T, F> apply(test::Probe<U, G> x) { return test::Probe<T, F>::make(x.v); }
};

template <class T, int F>
struct ScalarOps<test::Probe<T, F>> {
  using P = test::Probe<T, F>;
  template <class Out>
  static SinCos<Out> sin_cos(P a) {
    return {Out::make(std::sin(a.v)), Out::make(std::cos(a.v))};
  }
  static P half(P x) { return P{0.5 * x.v}; }
  static P select(bool c, P a, P b) { return c ? a : b; }
  static int sign(P x) { return (x.v > 0) - (x.v < 0); }
  static P zero() { return P{0.0}; }
  static P one() { return P{1.0}; }
  static P div(P a, P b) { return P::make(a.v / b.v); }
};

}  // namespace cograsp::num
