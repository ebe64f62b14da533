// Test vectors of the fixed-point arithmetic, run identically on the host and in a Cortex-M image
// under qemu: each operation over a deterministic pseudo-random input stream, its results folded
// into a 64-bit FNV-1a hash and printed as one line per operation. Equal lines mean bit-identical
// results on both targets.
#pragma once

#include <cstdint>

#include "firmware/model/fixed_model.hpp"
#include "firmware/num/fixed_math.hpp"
#include "tables/format/crc32.hpp"
#include "tables/format/fnv1a.hpp"

namespace cograsp::test {

// The results' hash: the tables' FNV-1a, fed whole words.
struct Fnv64 : tables::Fnv1a64 {
  void add(std::uint32_t word) { add_u32(word); }
  void add(std::int32_t word) { add_u32(static_cast<std::uint32_t>(word)); }
};

class XorShift {
 public:
  explicit XorShift(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 7;
    s_ ^= s_ << 17;
    return s_;
  }
  // Random magnitudes of every size, so that small values and the limits both appear.
  std::int32_t raw() {
    const std::uint64_t r = next();
    const int bits = 1 + static_cast<int>(r % 32);
    return static_cast<std::int32_t>(static_cast<std::int64_t>(next()) >> (64 - bits));
  }

 private:
  std::uint64_t s_;
};

// "name count hash" with the hash in hex.
template <class Sink>
void emit(Sink& sink, const char* name, int count, std::uint64_t hash) {
  char line[64];
  int n = 0;
  for (const char* p = name; *p;) line[n++] = *p++;
  line[n++] = ' ';
  char digits[12];
  int d = 0;
  for (int c = count; c > 0 || d == 0; c /= 10) digits[d++] = static_cast<char>('0' + c % 10);
  while (d) line[n++] = digits[--d];
  line[n++] = ' ';
  for (int shift = 60; shift >= 0; shift -= 4) line[n++] = "0123456789abcdef"[(hash >> shift) & 0xF];
  line[n++] = '\n';
  line[n] = 0;
  sink(line);
}

template <class Op, class Sink>
void run(Sink& sink, const char* name, int count, std::uint64_t seed, Op op) {
  XorShift rng(seed);
  Fnv64 h;
  for (int i = 0; i < count; ++i) op(rng, h);
  emit(sink, name, count, h.value());
}

// Inputs are drawn into named values first: the order in which operands of one expression are
// evaluated is unspecified, and compilers for the two targets do pick different orders.
template <class Sink>
void run_arith_vectors(Sink& sink, int count) {
  using namespace num;
  run(sink, "add_q20", count, 1, [](XorShift& r, Fnv64& h) {
    const Fixed<20> a{r.raw()}, b{r.raw()};
    h.add((a + b).raw);
  });
  run(sink, "sub_q20", count, 2, [](XorShift& r, Fnv64& h) {
    const Fixed<20> a{r.raw()}, b{r.raw()};
    h.add((a - b).raw);
  });
  run(sink, "mul_q30_q28_to_q28", count, 3, [](XorShift& r, Fnv64& h) {
    const Fixed<30> a{r.raw()};
    const Fixed<28> b{r.raw()};
    h.add(narrow<Fixed<28>>(a * b).raw);
  });
  run(sink, "mul_q24_q17_to_q16", count, 4, [](XorShift& r, Fnv64& h) {
    const Fixed<24> a{r.raw()};
    const Fixed<17> b{r.raw()};
    h.add(narrow<Fixed<16>>(a * b).raw);
  });
  run(sink, "mac3_q30_q18_to_q18", count, 5, [](XorShift& r, Fnv64& h) {
    const Fixed<30> a1{r.raw()}, a2{r.raw()}, a3{r.raw()};
    const Fixed<18> b1{r.raw()}, b2{r.raw()}, b3{r.raw()};
    h.add(narrow<Fixed<18>>(a1 * b1 + a2 * b2 - a3 * b3).raw);
  });
  run(sink, "div_q24", count, 6, [](XorShift& r, Fnv64& h) {
    const Fixed<24> a{r.raw()}, b{r.raw()};
    h.add(div<24>(a, b).raw);
  });
  run(sink, "div_q20_by_q28_to_q16", count, 7, [](XorShift& r, Fnv64& h) {
    const Fixed<20> a{r.raw()};
    const Fixed<28> b{r.raw()};
    h.add(div<16>(a, b).raw);
  });
  run(sink, "sqrt_q24", count, 8, [](XorShift& r, Fnv64& h) { h.add(sqrt<24>(Fixed<24>{r.raw()}).raw); });
  run(sink, "sin_cos_q25_to_q30", count, 9, [](XorShift& r, Fnv64& h) {
    const auto sc = sin_cos<30>(Fixed<25>{static_cast<std::int32_t>(r.next())});
    h.add(sc.sin.raw);
    h.add(sc.cos.raw);
  });
  run(sink, "lu_solve_6x6_q21", count / 100, 10, [](XorShift& r, Fnv64& h) {
    model::JacobianMatrix A{}, X{};
    for (auto& row : A.a)
      for (auto& x : row)
        x = model::JacobianEntry{static_cast<std::int32_t>(static_cast<std::int64_t>(r.next()) >> 43)};
    const auto pivot = model::inverse_jacobian(A, X);
    h.add(pivot.raw);
    for (const auto& row : X.a)
      for (const auto& x : row) h.add(x.raw);
  });
  // The table checksum over random byte blocks.
  run(sink, "crc32_random_blocks", count / 100, 12, [](XorShift& r, Fnv64& h) {
    std::uint8_t block[97];
    for (auto& b : block) b = static_cast<std::uint8_t>(r.next());
    h.add(tables::crc32(block, sizeof block));
  });
  // The model on chains of random parameters (bit identity, not physics): FK, J, J̇q̇, RNEA, M.
  run(sink, "model_random_chain", count / 100, 11, [](XorShift& r, Fnv64& h) {
    using Q = model::FixedQuantities;
    const auto v = [&r](int drop) { return static_cast<std::int32_t>(r.raw() >> drop); };
    model::FixedChain6 c{};
    for (int i = 0; i < 6; ++i) {
      auto& j = c.joints[i];
      for (auto& row : j.rotation.m)
        for (auto& x : row) x = Q::Real{v(1)};
      j.origin = {Q::Length{v(2)}, Q::Length{v(2)}, Q::Length{v(2)}};
      j.axis = {Q::Real{v(1)}, Q::Real{v(1)}, Q::Real{v(1)}};
      auto& b = c.bodies[i];
      b.mass = Q::Mass{v(4)};
      b.com = {Q::Length{v(3)}, Q::Length{v(3)}, Q::Length{v(3)}};
      for (auto& row : b.inertia_com.m)
        for (auto& x : row) x = Q::Inertia{v(6)};
      c.drives[i] = {Q::Ratio{v(4)}, Q::Inertia{v(8)}, Q::Damping{v(8)}, Q::Torque{v(8)}, Q::Torque{v(8)}};
    }
    c.tool = {c.joints[0].rotation, c.joints[1].origin};
    model::RneaInput<Q, 6> in{};
    for (int i = 0; i < 6; ++i)
      in.q[i] = Q::Angle{v(0)}, in.qd[i] = Q::AngularVelocity{v(3)}, in.qdd[i] = Q::AngularAcceleration{v(3)};
    in.gravity = {Q::LinearAcceleration{v(6)}, Q::LinearAcceleration{v(6)}, Q::LinearAcceleration{v(6)}};
    in.tool_wrench = {{Q::Force{v(6)}, Q::Force{v(6)}, Q::Force{v(6)}},
                      {Q::Torque{v(6)}, Q::Torque{v(6)}, Q::Torque{v(6)}}};
    model::FixedKinematics6 k{};
    model::forward_kinematics(c, in.q, k);
    model::FixedJacobian6 J{};
    model::jacobian(c, k, J);
    const auto a = model::jdot_qdot(c, k, in.qd);
    model::JointVector<Q::Torque, 6> tau{};
    model::rnea(c, k.local, in, tau);
    model::JointMatrix<Q::Inertia, 6> M{};
    model::mass_matrix(c, k.local, M);
    for (int i = 0; i < 3; ++i) h.add(k.tool.origin[i].raw), h.add(a.linear[i].raw), h.add(a.angular[i].raw);
    for (int i = 0; i < 6; ++i) {
      h.add(tau[i].raw);
      for (int x = 0; x < 3; ++x) h.add(J.linear[i][x].raw), h.add(J.angular[i][x].raw);
      for (int j = 0; j < 6; ++j) h.add(M[i][j].raw);
    }
  });
}

}  // namespace cograsp::test
