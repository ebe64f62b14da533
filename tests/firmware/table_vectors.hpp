// The table reader on both targets: the small table of vector_table.cpp opened, and interpolated
// at every sample (and beyond the end) for both robots, every output's raw value folded into one
// hash. Equal lines on the host and under qemu mean the interpolation is bit-identical.
#pragma once

#include "tables/format/linked_table.hpp"
#include "tables/reader/table_interpolator.hpp"
#include "tests/firmware/arith_vectors.hpp"

namespace cograsp::test {

// The identity vector_table.cpp was made with (tests/fuzz/table_seeds.cpp --cpp).
inline constexpr std::uint64_t kVectorTableModelHash = 0x1234;

template <class Sink>
void run_table_vectors(Sink& sink) {
  using namespace tables;
  TableView view;
  const TableError e = view.open(kLinkedTable, kLinkedTableSize, {2, true, 400, kVectorTableModelHash});
  emit(sink, "table_open", static_cast<int>(e), kLinkedTableSize);
  if (e != TableError::ok) return;
  const TableInterpolator interp(view);
  Fnv64 h;
  const std::uint32_t n = view.header().sample_count + 8;
  RobotReference ref[2];
  for (std::uint32_t i = 0; i < n; ++i) {
    interp.at_with_joints(i, ref);
    for (const RobotReference& r : ref) {
      for (int j = 0; j < 6; ++j) h.add(r.q[j].raw), h.add(r.dq[j].raw), h.add(r.ddq[j].raw);
      for (int c = 0; c < 3; ++c) {
        h.add(r.position[c].raw), h.add(r.velocity[c].raw), h.add(r.acceleration[c].raw);
        h.add(r.angular_velocity[c].raw), h.add(r.angular_acceleration[c].raw);
        for (int d = 0; d < 3; ++d) h.add(r.rotation.m[c][d].raw);
      }
      h.add(r.normal_force.raw);
    }
  }
  emit(sink, "table_interpolation", static_cast<int>(n), h.value());
}

}  // namespace cograsp::test
