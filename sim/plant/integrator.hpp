// CVODE (BDF, dense direct linear solver) over the plant, from one controller tick to the next. The
// torques change at every tick, so the integrator restarts there (CVodeReInit) instead of stepping
// across the jump; root functions stop it at contact onset and loss.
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
  Integrator(const Plant& plant, const std::vector<double>& y0, double relative_tolerance = 1e-6);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Integrates from time() to t_end; root events found on the way are appended.
  void advance_to(double t_end, std::vector<RootEvent>& events);
  double time() const { return t_; }
  const double* state() const;
  void restart();
  long steps() const;            // since the start, over all restarts
  long setups() const;           // factorisations of the Newton matrix
  long rhs_evaluations() const;  // of the plant, the Jacobian's differences included

 private:
  const Plant* plant_;
  void* context_ = nullptr;  // SUNContext
  void* y_ = nullptr;        // N_Vector
  void* matrix_ = nullptr;   // SUNMatrix
  void* solver_ = nullptr;   // SUNLinearSolver
  void* cvode_ = nullptr;
  void* jacobian_ = nullptr;  // the reused finite-difference Jacobian (integrator.cpp)
  double t_ = 0;
  long total_steps_ = 0, total_setups_ = 0;
};

}  // namespace cograsp::sim
