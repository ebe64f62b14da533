// Test helpers: a double chain converted parameter by parameter into the fixed-point formats.
#pragma once

#include "firmware/model/chain.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "firmware/model/quantities.hpp"
#include "firmware/num/fixed_host.hpp"

namespace cograsp::test {

using FQ = model::FixedQuantities;

template <class T>
num::Vec3<T> to_fixed_v(const num::Vec3<double>& v) {
  return {num::to_fixed_as<T>(v.x), num::to_fixed_as<T>(v.y), num::to_fixed_as<T>(v.z)};
}

template <class T>
num::Mat3<T> to_fixed_m(const num::Mat3<double>& m) {
  num::Mat3<T> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = num::to_fixed_as<T>(m.m[i][j]);
  return r;
}

template <class T>
num::Vec3<double> to_double_v(const num::Vec3<T>& v) {
  return {num::to_double(v.x), num::to_double(v.y), num::to_double(v.z)};
}

template <int N>
model::Chain<FQ, N> to_fixed_chain(const model::Chain<model::DoubleQuantities, N>& c) {
  model::Chain<FQ, N> f{};
  for (int i = 0; i < N; ++i) {
    f.joints[i] = {to_fixed_m<FQ::Real>(c.joints[i].rotation), to_fixed_v<FQ::Length>(c.joints[i].origin),
                   to_fixed_v<FQ::Real>(c.joints[i].axis)};
    f.bodies[i] = {num::to_fixed_as<FQ::Mass>(c.bodies[i].mass), to_fixed_v<FQ::Length>(c.bodies[i].com),
                   to_fixed_m<FQ::Inertia>(c.bodies[i].inertia_com)};
    const auto& d = c.drives[i];
    f.drives[i] = {num::to_fixed_as<FQ::Ratio>(d.gear_ratio), num::to_fixed_as<FQ::Inertia>(d.rotor_inertia),
                   num::to_fixed_as<FQ::Damping>(d.viscous), num::to_fixed_as<FQ::Torque>(d.coulomb_positive),
                   num::to_fixed_as<FQ::Torque>(d.coulomb_negative)};
  }
  f.tool = {to_fixed_m<FQ::Real>(c.tool.rotation), to_fixed_v<FQ::Length>(c.tool.origin)};
  return f;
}

}  // namespace cograsp::test
