// A 3-vector whose element type carries the quantity (double on the host, a Q format in firmware).
//
// Arithmetic keeps the element type where the math does (sums, differences) and widens where it must
// (products): a product's type is whatever `a * b` gives, so a fixed-point cross product comes back
// wide and has to be narrowed into the quantity it stands for.
#pragma once

#include "firmware/num/scalar.hpp"

namespace cograsp::num {

template <class T>
struct Vec3 {
  T x, y, z;

  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  static constexpr Vec3 zero() { return {num::zero<T>(), num::zero<T>(), num::zero<T>()}; }
};

template <class T>
constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

template <class T>
constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

template <class T>
constexpr Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}

template <class T>
constexpr Vec3<T>& operator+=(Vec3<T>& a, const Vec3<T>& b) {
  a = a + b;
  return a;
}

template <class T>
constexpr Vec3<T>& operator-=(Vec3<T>& a, const Vec3<T>& b) {
  a = a - b;
  return a;
}

// Scalar times vector: element type of the product.
template <class S, class T>
constexpr auto scale(const S& s, const Vec3<T>& v) -> Vec3<decltype(s * v.x)> {
  return {s * v.x, s * v.y, s * v.z};
}

template <class A, class B>
constexpr auto dot(const Vec3<A>& a, const Vec3<B>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class A, class B>
constexpr auto cross(const Vec3<A>& a, const Vec3<B>& b) -> Vec3<decltype(a.y * b.z - a.z * b.y)> {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class Out, class In>
struct Narrow<Vec3<Out>, Vec3<In>> {
  static constexpr Vec3<Out> apply(const Vec3<In>& v) { return {narrow<Out>(v.x), narrow<Out>(v.y), narrow<Out>(v.z)}; }
};

// Element-wise narrowing of a vector: narrow_v<Torque>(cross(r, f)).
template <class Out, class In>
constexpr Vec3<Out> narrow_v(const Vec3<In>& v) {
  return Narrow<Vec3<Out>, Vec3<In>>::apply(v);
}

}  // namespace cograsp::num
