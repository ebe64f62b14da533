// Whether a joint turns about a principal axis ±e_k of its frame, as most robot joints do: then
// the joint's rotation needs two columns of products instead of a full rotation matrix
// (kinematics.hpp). A property of the chain, found once by its builder, the same in every cycle.
#pragma once

#include "firmware/num/mat3.hpp"

namespace cograsp::model {

// k and the sign when a = ±e_k exactly; k = -1 for any other axis.
struct PrincipalAxis {
  int k;
  int sign;
};

template <class Real>
constexpr PrincipalAxis principal_axis(const num::Vec3<Real>& a) {
  // Equality by two comparisons: every scalar type here orders, not all compare equal (jets).
  const auto is = [](const Real& x, const Real& y) { return !(x < y) && !(y < x); };
  const Real one = num::one<Real>();
  PrincipalAxis p{-1, 1};
  for (int c = 0; c < 3; ++c)
    if (num::sign(a[(c + 1) % 3]) == 0 && num::sign(a[(c + 2) % 3]) == 0 && (is(a[c], one) || is(a[c], -one)))
      p = {c, num::sign(a[c])};
  return p;
}

}  // namespace cograsp::model
