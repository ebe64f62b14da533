// Two-point Hermite basis on the unit interval, in fixed point. With n orders f, f', ..., f^(n-1)
// known at both ends (derivatives taken in τ, that is scaled by h^i), the interpolant of degree
// 2n-1 is  p(τ) = Σ_i f^(i)(0) A_{n,i}(τ) + Σ_i f^(i)(1) (-1)^i A_{n,i}(1-τ)  with
//     A_{n,i}(τ) = τ^i / i! · (1-τ)^n · Σ_{k=0}^{n-1-i} C(n-1+k, k) τ^k.
// All weights are computed every cycle (constant time); |A| <= 1, held in Q1.30.
#pragma once

#include <cstdint>

#include "firmware/num/fixed.hpp"
#include "tables/format/table_format.hpp"

namespace cograsp::tables {

struct HermiteWeights {
  // [n-1][i]: weight of the i-th scaled derivative at the left knot and at the right knot (the
  // sign (-1)^i included), Q1.30.
  std::int32_t left[kMaxOrders][kMaxOrders];
  std::int32_t right[kMaxOrders][kMaxOrders];
};

// tau in Q1.30, 0 <= tau <= 1.
HermiteWeights hermite_weights(num::Fixed<30> tau);

}  // namespace cograsp::tables
