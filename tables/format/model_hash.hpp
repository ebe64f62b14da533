// The model hash of a table: FNV-1a over the fixed-point parameters of every robot's chain (joint
// geometry, link inertia, drives, tool frame) and its gravity vector in the base frame, in a fixed
// order, as the raw int32 words the controller computes with. The host computes it from the
// scenario's models converted to fixed point; the firmware from the model compiled into it.
#pragma once

#include <cstdint>

#include "firmware/model/chain.hpp"
#include "firmware/model/fixed_quantities.hpp"
#include "tables/format/fnv1a.hpp"

namespace cograsp::tables {

struct RobotModel {
  model::Chain<model::FixedQuantities, 6> chain;
  num::Vec3<model::FixedQuantities::LinearAcceleration> gravity_in_base;
};

namespace detail {

template <class T>
constexpr void hash(Fnv1a64& h, T x) {
  h.add_u32(static_cast<std::uint32_t>(x.raw));
}
template <class T>
constexpr void hash(Fnv1a64& h, const num::Vec3<T>& v) {
  hash(h, v.x), hash(h, v.y), hash(h, v.z);
}
template <class T>
constexpr void hash(Fnv1a64& h, const num::Mat3<T>& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) hash(h, m.m[i][j]);
}

}  // namespace detail

constexpr std::uint64_t model_hash(const RobotModel* robots, int count) {
  Fnv1a64 h;
  h.add_u32(static_cast<std::uint32_t>(count));
  for (int r = 0; r < count; ++r) {
    const auto& c = robots[r].chain;
    for (int i = 0; i < 6; ++i) {
      detail::hash(h, c.joints[i].rotation), detail::hash(h, c.joints[i].origin), detail::hash(h, c.joints[i].axis);
      detail::hash(h, c.bodies[i].mass), detail::hash(h, c.bodies[i].com), detail::hash(h, c.bodies[i].inertia_com);
      const auto& d = c.drives[i];
      detail::hash(h, d.gear_ratio), detail::hash(h, d.rotor_inertia), detail::hash(h, d.viscous);
      detail::hash(h, d.coulomb_positive), detail::hash(h, d.coulomb_negative);
    }
    detail::hash(h, c.tool.rotation), detail::hash(h, c.tool.origin);
    detail::hash(h, robots[r].gravity_in_base);
  }
  return h.value();
}

}  // namespace cograsp::tables
