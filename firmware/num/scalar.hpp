// Scalar operations that the generic algorithms use, dispatched by type.
//
// The robot model and the controller are written once and instantiated with `double` (host) and with
// fixed-point quantity types (firmware). Every place where a value changes its representation is
// spelled out with `narrow<Out>(x)`: a no-op for double, a rounding and saturating shift for fixed
// point. Specialisations for other scalar types live beside those types (see fixed.hpp).
#pragma once

#include <utility>

namespace cograsp::num {

// Narrow<Out, In>::apply converts a value (often a wide product) into the representation Out.
template <class Out, class In>
struct Narrow;

template <>
struct Narrow<double, double> {
  static constexpr double apply(double x) { return x; }
};

// Representation change, explicit at every use.
template <class Out, class In>
constexpr Out narrow(const In& x) {
  return Narrow<Out, In>::apply(x);
}

// Elementary functions of a scalar type. The primary template is empty on purpose: a type without
// a specialisation cannot be used where these are needed.
template <class T>
struct ScalarOps;

template <class T>
struct SinCos {
  T sin;
  T cos;
};

// sin and cos of an angle, in the representation Out (for fixed point: the dimensionless format).
template <class Out, class Angle>
constexpr SinCos<Out> sin_cos(const Angle& a) {
  return ScalarOps<Angle>::template sin_cos<Out>(a);
}

// x / 2, exact for double, round-to-nearest for fixed point.
template <class T>
constexpr T half(const T& x) {
  return ScalarOps<T>::half(x);
}

// Branch-free selection: a if c else b. Fixed-point types implement it without a jump.
template <class T>
constexpr T select(bool c, const T& a, const T& b) {
  return ScalarOps<T>::select(c, a, b);
}

// Sign of x as -1, 0 or +1 in the representation T.
template <class T>
constexpr int sign(const T& x) {
  return ScalarOps<T>::sign(x);
}

// x / 2^n for n >= 0 (fixed point: rounded).
template <class T>
constexpr T shift_down(const T& x, int n) {
  return ScalarOps<T>::shift_down(x, n);
}

// term(0) + term(1) + ... + term(N-1), written out rather than looped: each partial sum has its own
// type, so that a fixed-point sum's proven interval grows term by term (fixed.hpp) and the additions
// stay plain for as long as they cannot overflow.
template <int N, class Term>
constexpr auto sum_of(Term&& term) {
  return [&]<int... I>(std::integer_sequence<int, I...>) {
    return (... + term(I));
  }
  (std::make_integer_sequence<int, N>{});
}

template <class T>
constexpr T zero() {
  return ScalarOps<T>::zero();
}

// The unit of a dimensionless type (for fixed point only formats that can hold 1 provide it).
template <class T>
constexpr T one() {
  return ScalarOps<T>::one();
}

// A constant of the representation T, known at compile time (fixed point: consteval rounding, so
// no floating point reaches the image).
template <class T>
struct Constant;
template <class T>
consteval T constant(double v) {
  return Constant<T>::make(v);
}

// a / b and sqrt(x) in the representation Out: exact for double, rounded (constant time) for fixed
// point. Specialised beside each scalar type, like Narrow.
template <class Out, class A, class B>
struct Divide;
template <class Out, class A, class B>
constexpr Out divide(const A& a, const B& b) {
  return Divide<Out, A, B>::apply(a, b);
}

template <class Out, class In>
struct SquareRoot;
template <class Out, class In>
constexpr Out square_root(const In& x) {
  return SquareRoot<Out, In>::apply(x);
}

}  // namespace cograsp::num
