// A 3x3 matrix (row-major) with a quantity element type, for rotations (dimensionless) and inertia
// tensors. Products widen like Vec3's; see vec3.hpp.
#pragma once

#include "firmware/num/vec3.hpp"

namespace cograsp::num {

template <class T>
struct Mat3 {
  T m[3][3];

  constexpr Vec3<T> row(int i) const { return {m[i][0], m[i][1], m[i][2]}; }
  constexpr Vec3<T> col(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};

template <class T>
constexpr Mat3<T> transpose(const Mat3<T>& a) {
  Mat3<T> t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
  return t;
}

template <class T>
constexpr Mat3<T> operator+(const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> s{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.m[i][j] = a.m[i][j] + b.m[i][j];
  return s;
}

// A v, wide element type.
template <class A, class B>
constexpr auto operator*(const Mat3<A>& a, const Vec3<B>& v) {
  return Vec3<decltype(a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z)>{
      a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
      a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

// A^T v, without forming the transpose.
template <class A, class B>
constexpr auto transpose_times(const Mat3<A>& a, const Vec3<B>& v) {
  return Vec3<decltype(a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z)>{
      a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z, a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
      a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}

// A B with the product narrowed into Out element by element.
template <class Out, class A, class B>
constexpr Mat3<Out> mul(const Mat3<A>& a, const Mat3<B>& b) {
  Mat3<Out> c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c.m[i][j] = narrow<Out>(a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]);
  return c;
}

// A^T B with the product narrowed into Out.
template <class Out, class A, class B>
constexpr Mat3<Out> transpose_mul(const Mat3<A>& a, const Mat3<B>& b) {
  Mat3<Out> c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c.m[i][j] = narrow<Out>(a.m[0][i] * b.m[0][j] + a.m[1][i] * b.m[1][j] + a.m[2][i] * b.m[2][j]);
  return c;
}

template <class T>
constexpr Mat3<T> identity3(const T& one) {
  const T o = zero<T>();
  return {{{one, o, o}, {o, one, o}, {o, o, one}}};
}

}  // namespace cograsp::num
