#include "planner_host/task/admittance_choice.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cograsp::task {
namespace {

// The lightest first (the least drift force), up to the scenario's own, which always qualifies: its
// poles are the reference.
std::vector<double> candidates(double scenario_k_M) {
  std::vector<double> k_M;
  for (int m = 30; m / 100.0 < scenario_k_M; m += 5) k_M.push_back(m / 100.0);
  k_M.push_back(scenario_k_M);
  return k_M;
}

bool same_pole(std::complex<double> p, std::complex<double> q) {
  return std::abs(p - q) <= 0.01 * std::abs(q);
}

// The least damped pole of `of` that has no equal in `other`.
Mode least_damped_moved(const std::vector<std::complex<double>>& of, const std::vector<std::complex<double>>& other) {
  Mode worst{INFINITY, 0};
  for (const std::complex<double> p : of) {
    if (std::any_of(other.begin(), other.end(), [&](std::complex<double> q) { return same_pole(p, q); })) continue;
    const Mode m = mode_of(p);
    if (m.damping_ratio < worst.damping_ratio) worst = m;
  }
  return worst;
}

}  // namespace

bool keeps_damping(const std::vector<std::complex<double>>& candidate,
                   const std::vector<std::complex<double>>& scenario, double damping_min) {
  return std::all_of(candidate.begin(), candidate.end(), [&](std::complex<double> p) {
    const double zeta = mode_of(p).damping_ratio;
    if (zeta >= damping_min) return true;
    return std::any_of(scenario.begin(), scenario.end(), [&](std::complex<double> q) {
      return same_pole(p, q) && zeta >= mode_of(q).damping_ratio - 1e-3;
    });
  });
}

AdmittanceChoice choose_admittance(const std::vector<ContactLoop>& loops, const scenario::AdmittanceSettings& base) {
  if (loops.empty()) throw std::invalid_argument("admittance choice: no configurations");
  std::vector<std::vector<std::complex<double>>> reference;
  for (const ContactLoop& l : loops) reference.push_back(l.poles(base));
  // The configuration that failed last is tried first: most candidates fail at the same one.
  std::vector<std::size_t> order(loops.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  AdmittanceChoice out;
  out.admittance = base;
  for (const double k_M : candidates(base.k_M[0])) {
    ++out.candidates_tried;
    scenario::AdmittanceSettings a = base;
    a.k_M[0] = k_M;
    std::vector<std::vector<std::complex<double>>> poles(loops.size());
    bool holds = true;
    for (std::size_t n = 0; n < order.size() && holds; ++n) {
      const std::size_t k = order[n];
      poles[k] = loops[k].poles(a);
      if (keeps_damping(poles[k], reference[k], kAdmittanceDampingMin)) continue;
      holds = false;
      std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
                  order.begin() + static_cast<std::ptrdiff_t>(n) + 1);
    }
    if (!holds) continue;
    out.admittance = a;
    out.mode = out.scenario_mode = {INFINITY, 0};
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const Mode mine = least_damped_moved(poles[k], reference[k]), theirs = least_damped_moved(reference[k], poles[k]);
      if (mine.damping_ratio < out.mode.damping_ratio) out.mode = mine;
      if (theirs.damping_ratio < out.scenario_mode.damping_ratio) out.scenario_mode = theirs;
    }
    out.drift_factor = std::sqrt(k_M / base.k_M[0]);
    return out;
  }
  return out;  // not reached: the scenario's own axis, the last candidate, keeps its own poles
}

}  // namespace cograsp::task
