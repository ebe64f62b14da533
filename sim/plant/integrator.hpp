// ARKODE over the plant, from one controller tick to the next. The torques change at every tick, so
// every tick ends a step exactly (a stop time) and the next starts from there with the new ones; a
// Runge–Kutta step keeps nothing from the last one but its size, so no restart is needed. Root
// functions stop it at contact onset and loss.
//
// The rigid plant's stiffest modes (the pads' and bristles' damping, the drives' smoothed Coulomb
// friction: |λ| up to about 5e3/s) leave an explicit method stable at a tick, so it is integrated
// explicitly (Cash–Karp 5(4)). Elastic joints put the wrist's light links behind the gears (|λ| up to
// 1.3e6/s): then the contacts, gears and Coulomb friction (Plant::implicit_derivatives) are taken
// implicitly and the free rigid bodies explicitly (ARK4(3)6L, an additive Runge–Kutta pair), with a
// Newton matrix that only the implicit part's rows need (reduced_newton_solver.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/plant/plant.hpp"

namespace cograsp::sim {

struct RootEvent {
  double t;
  int contact;  // 0 or 1
  bool onset;   // true: contact made, false: lost
};

class Integrator {
 public:
  // The absolute tolerances scale with the relative one (integrator.cpp).
  Integrator(const Plant& plant, const std::vector<double>& y0, double relative_tolerance = 1e-6);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Integrates from time() to t_end; root events found on the way are appended.
  void advance_to(double t_end, std::vector<RootEvent>& events);
  double time() const { return t_; }
  const double* state() const;
  long steps() const;            // since the start
  long setups() const;           // factorisations of the Newton matrix (elastic joints)
  long rhs_evaluations() const;  // of the whole plant or its explicit part (elastic joints)

 private:
  const Plant* plant_;
  void* context_ = nullptr;           // SUNContext
  void* y_ = nullptr;                 // N_Vector
  void* matrix_ = nullptr;            // SUNMatrix
  void* solver_ = nullptr;            // SUNLinearSolver
  void* nonlinear_solver_ = nullptr;  // SUNNonlinearSolver
  void* arkode_ = nullptr;
  void* jacobian_ = nullptr;  // the implicit part's reused finite-difference Jacobian (integrator.cpp)
  double t_ = 0;
};

}  // namespace cograsp::sim
