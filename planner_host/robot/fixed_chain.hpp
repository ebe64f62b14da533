// A double chain converted parameter by parameter into another quantity policy (the
// fixed-point formats, or the range probes), and back; and the model hash of robots so converted.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "firmware/model/chain.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "firmware/model/quantities.hpp"
#include "firmware/num/fixed_host.hpp"
#include "tables/format/model_hash.hpp"
#include "tables/format/table_format.hpp"

namespace cograsp::robot {

using FQ = model::FixedQuantities;

// from_double<T>(x): rounds into a fixed-point format; other scalar types construct from x.
template <class T>
T from_double(double x) {
  if constexpr (requires { num::to_fixed_as<T>(x).raw; }) {
    return num::to_fixed_as<T>(x);
  } else {
    return T::make(x);
  }
}

template <class T>
num::Vec3<T> from_double_v(const num::Vec3<double>& v) {
  return {from_double<T>(v.x), from_double<T>(v.y), from_double<T>(v.z)};
}

template <class T>
num::Mat3<T> from_double_m(const num::Mat3<double>& m) {
  num::Mat3<T> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = from_double<T>(m.m[i][j]);
  return r;
}

template <class T>
num::Vec3<double> to_double_v(const num::Vec3<T>& v) {
  return {num::to_double(v.x), num::to_double(v.y), num::to_double(v.z)};
}

template <class T>
num::Mat3<double> to_double_m(const num::Mat3<T>& m) {
  num::Mat3<double> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = num::to_double(m.m[i][j]);
  return r;
}

template <class Q, int N>
model::Chain<Q, N> convert_chain(const model::Chain<model::DoubleQuantities, N>& c) {
  model::Chain<Q, N> f{};
  for (int i = 0; i < N; ++i) {
    f.joints[i] = {from_double_m<typename Q::Real>(c.joints[i].rotation),
                   from_double_v<typename Q::Length>(c.joints[i].origin),
                   from_double_v<typename Q::Real>(c.joints[i].axis)};
    f.joints[i].principal = model::principal_axis(f.joints[i].axis);  // of the converted axis: exactly ±1?
    f.bodies[i] = {from_double<typename Q::Mass>(c.bodies[i].mass), from_double_v<typename Q::Length>(c.bodies[i].com),
                   from_double_m<typename Q::Inertia>(c.bodies[i].inertia_com)};
    const auto& d = c.drives[i];
    f.drives[i] = {from_double<typename Q::Ratio>(d.gear_ratio), from_double<typename Q::Inertia>(d.rotor_inertia),
                   from_double<typename Q::Damping>(d.viscous), from_double<typename Q::Torque>(d.coulomb_positive),
                   from_double<typename Q::Torque>(d.coulomb_negative)};
  }
  f.tool = {from_double_m<typename Q::Real>(c.tool.rotation), from_double_v<typename Q::Length>(c.tool.origin)};
  return f;
}

template <int N>
model::Chain<FQ, N> to_fixed_chain(const model::Chain<model::DoubleQuantities, N>& c) {
  return convert_chain<FQ>(c);
}

// One robot as the controller holds its model: the chain, and gravity in the robot's base frame.
struct PlacedChain {
  model::Chain<model::DoubleQuantities, 6> chain;
  num::Vec3<double> gravity_in_base;
};

// The model hash (tables::model_hash) of robots in the firmware's fixed-point formats: what a table
// and the controller's configuration must agree on.
inline std::uint64_t fixed_model_hash(std::span<const PlacedChain> robots) {
  std::array<tables::RobotModel, tables::kMaxRobots> models{};
  const int count = static_cast<int>(std::min(robots.size(), models.size()));
  for (int r = 0; r < count; ++r) {
    models[r].chain = to_fixed_chain(robots[r].chain);
    models[r].gravity_in_base = from_double_v<FQ::LinearAcceleration>(robots[r].gravity_in_base);
  }
  return tables::model_hash(models.data(), count);
}

}  // namespace cograsp::robot
