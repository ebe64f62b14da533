// Grasp-force regulation: a correction δ of the virtual penetration along each contact normal that
// holds the measured f_N on the table's planned f_N* (issue 20; the paper's law is δ = 0, its
// section V.B and Fig. 7). Geometric errors of uncalibrated robots move the pads along the normals
// by millimetres, and k₁ turns each millimetre into 10 N; δ removes that, the admittance (6) keeps
// its own dynamics.
//
// Integral action with a rate limit and a bounded correction (anti-windup: δ never leaves ±δ_max,
// and at the bound the supervisor latches grasp_correction_limit):
//   δ_{k+1} = clamp(δ_k + clamp(g e, ±Δδ_max), ±δ_max),   g = ω_I Δt / k₁  (m/N per cycle)
// While pressing the object rests on its support, so each pad's force is its own: e = f_N* − f_N of
// that pad. While carrying the object floats between the pads: a difference of the two corrections
// only moves it along the normal (the forces' difference is the object's inertia, not the grasp's),
// so both take the same step from the mean error, the internal force's, and nothing integrates the
// unobservable difference (an F/T scale error of 1 % would otherwise walk the object 1.6 mm/s).
#pragma once

#include "firmware/control/controller_config.hpp"
#include "firmware/control/position_loop.hpp"

namespace cograsp::control {

template <class P>
struct GraspForceState {
  using Q = typename P::Model;
  typename Q::Force force_error;              // f_N* − f_N of this cycle
  typename Q::Force settle_error;             // the same low-passed: what the press's end is judged on
  typename Q::Length penetration_correction;  // δ, along the contact normal into the object
};

// One step for both robots. planned[r] is f_N* of the table sample in use (the first one while
// pressing), measured[r] the sensor's f_N. Every branch is a select: the cost does not depend on
// the mode or the data.
template <class P>
constexpr void grasp_force_step(const GraspForceConfig<P>& c, bool pressing, bool carrying,
                                const typename P::Model::Force (&planned)[kRobots],
                                const typename P::Model::Force (&measured)[kRobots], GraspForceState<P> (&s)[kRobots]) {
  using Q = typename P::Model;
  using Force = typename Q::Force;
  using Length = typename Q::Length;
  for (int r = 0; r < kRobots; ++r) {
    s[r].force_error = planned[r] - measured[r];
    s[r].settle_error += num::narrow<Force>(c.settle_filter * (s[r].force_error - s[r].settle_error));
  }
  const Force internal = num::half(s[0].force_error) + num::half(s[1].force_error);
  for (int r = 0; r < kRobots; ++r) {
    const Force e = num::select(carrying, internal, s[r].force_error);
    const Length step = clamp_symmetric(num::narrow<Length>(c.gain * e), c.step_max);
    const Length next = s[r].penetration_correction + num::select(pressing || carrying, step, num::zero<Length>());
    s[r].penetration_correction = clamp_symmetric(next, c.correction_max);
  }
}

}  // namespace cograsp::control
