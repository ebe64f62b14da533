// LuGre friction proportional to the normal load (Canudas de Wit, Olsson, Åström, Lischinsky 1995):
// F = -f_N (σ0 z + σ1 z'),  z' = u - σ0 |u| z / μ,  for the bristle deflection z (m) of one contact
// and the pad's velocity u relative to the surface. Below μ f_N the bristles deflect elastically and
// the contact sticks (z' = 0 at rest, no creep under a constant load); at μ f_N it slides. Two
// tangential components share |u| (isotropic); the torsion about the normal is a third, separate one.
#pragma once

#include <cmath>

namespace cograsp::sim {

struct LuGre {
  double mu = 0.479;
  double sigma0_per_m = 2e4;   // bristle stiffness per newton of normal force
  double sigma1_s_per_m = 20;  // bristle damping per newton of normal force

  // z' for a bristle deflection z, the velocity u along it and the speed |u| that scales it.
  double bristle_rate(double z, double u, double speed) const { return u - sigma0_per_m * speed * z / mu; }
  // The friction force on the moving side (opposing u), for normal force f_N.
  double force(double normal_force, double z, double rate) const {
    return -normal_force * (sigma0_per_m * z + sigma1_s_per_m * rate);
  }
};

}  // namespace cograsp::sim
