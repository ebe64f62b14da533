#include "planner_host/task/grasp_force_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cograsp::task {
namespace {

// Every f_I in [lower, upper] keeps the band and the cone of both contacts at that sample.
struct Tube {
  std::vector<double> lower, upper;
  std::size_t size() const { return lower.size(); }
};

Tube internal_force_tube(const GraspForceModel& m, const std::array<ContactSeries, 2>& contacts) {
  const std::size_t n = contacts[0].normal_N.size();
  Tube t{std::vector<double>(n, -std::numeric_limits<double>::infinity()),
         std::vector<double>(n, std::numeric_limits<double>::infinity())};
  for (const ContactSeries& c : contacts)
    for (std::size_t k = 0; k < n; ++k) {
      const double motion = c.normal_N[k] - m.internal_force_N;  // the object's share of f_N
      t.lower[k] =
          std::max({t.lower[k], m.normal_force_min_N - motion, c.tangential_N[k] / m.friction_coefficient - motion});
      t.upper[k] = std::min(t.upper[k], m.normal_force_max_N - motion);
    }
  return t;
}

// How well an internal-force profile keeps the tube: its worst margin over the motion (the distance
// to the nearer wall, negative outside), ties broken by the mean margin. Where both contacts bind
// at one sample, from opposite walls, the worst margin cannot move and would leave the rest of the
// motion unchosen. Both terms are concave in the profile.
struct TubeMargin {
  double worst = std::numeric_limits<double>::infinity(), mean = 0;
  double score() const { return worst + 1e-3 * mean; }
};
TubeMargin tube_margin(const Tube& t, const std::vector<double>& f) {
  TubeMargin out;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double m = std::min(f[k] - t.lower[k], t.upper[k] - f[k]);
    out.worst = std::min(out.worst, m), out.mean += m / static_cast<double>(t.size());
  }
  return out;
}

// Zero-phase Gaussian smoothing, the ends held (the plan starts and ends at rest).
std::vector<double> gaussian_smooth(const std::vector<double>& x, double sigma_samples) {
  const long n = static_cast<long>(x.size());
  if (!(sigma_samples > 0)) return x;
  const long radius = static_cast<long>(std::ceil(4 * sigma_samples));
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0;
  for (long i = -radius; i <= radius; ++i)
    sum += w[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * (i / sigma_samples) * (i / sigma_samples));
  std::vector<double> y(x.size());
  for (long k = 0; k < n; ++k) {
    double a = 0;
    for (long i = -radius; i <= radius; ++i)
      a += w[static_cast<std::size_t>(i + radius)] * x[static_cast<std::size_t>(std::clamp(k + i, 0L, n - 1))];
    y[static_cast<std::size_t>(k)] = a / sum;
  }
  return y;
}

std::vector<double> blended(double f0, const std::vector<double>& f, double share) {
  std::vector<double> out(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) out[k] = f0 + share * (f[k] - f0);
  return out;
}

// The share λ of the smoothed centre (against f_I0) with the best margin score: the score is concave
// in λ (minima and sums of linear functions), so a golden-section search finds it; the tie-break
// never buys mean margin with worst margin against the constant force (λ = 0).
double best_blend(const Tube& t, double f0, const std::vector<double>& centre) {
  const auto J = [&](double share) { return tube_margin(t, blended(f0, centre, share)).score(); };
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double a = 0, b = 1, x1 = b - g * (b - a), x2 = a + g * (b - a), j1 = J(x1), j2 = J(x2);
  for (int i = 0; i < 40; ++i) {
    if (j1 < j2)
      a = x1, x1 = x2, j1 = j2, x2 = a + g * (b - a), j2 = J(x2);
    else
      b = x2, x2 = x1, j2 = j1, x1 = b - g * (b - a), j1 = J(x1);
  }
  double best = 0.5 * (a + b), j_best = J(best);
  for (double end : {0.0, 1.0})
    if (J(end) > j_best) best = end, j_best = J(end);
  return tube_margin(t, blended(f0, centre, best)).worst < tube_margin(t, blended(f0, centre, 0)).worst ? 0.0 : best;
}

ForceMargins margins_of(const GraspForceModel& m, const std::array<std::vector<double>, 2>& normal,
                        const std::array<ContactSeries, 2>& contacts) {
  ForceMargins out{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < normal[i].size(); ++k) {
      const double f = normal[i][k];
      out.band_N = std::min({out.band_N, f - m.normal_force_min_N, m.normal_force_max_N - f});
      out.cone_N = std::min(out.cone_N, f - contacts[i].tangential_N[k] / m.friction_coefficient);
    }
  return out;
}

// Δx(t) for a normal force f(t) on one pad. The pad's depth p into the face follows the contact,
// d_c ṗ + k_c p = f (exact for f linear between samples), and the admittance along the normal,
// m p̈ + d ṗ + k₁ (p − Δx) = −f (the set-point Δx deep, the measured force pushing back), gives
// Δx = p + (m p̈ + d ṗ + f) / k₁ with p̈ = (ḟ − k_c ṗ) / d_c.
std::vector<double> penetration_for(const GraspForceModel& m, double h, const std::vector<double>& f,
                                    const std::vector<double>& task_mass) {
  const std::size_t n = f.size();
  const double kc = m.contact_stiffness_N_m, dc = m.contact_damping_N_s_m, tau = dc / kc, decay = std::exp(-h / tau);
  std::vector<double> p(n), out(n);
  p[0] = f[0] / kc;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double rate = (f[k + 1] - f[k]) / h;
    p[k + 1] = (f[k + 1] - rate * tau) / kc + (p[k] - (f[k] - rate * tau) / kc) * decay;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k > 0 ? k - 1 : 0, b = std::min(k + 1, n - 1);
    const double df = b > a ? (f[b] - f[a]) / (static_cast<double>(b - a) * h) : 0.0;
    const double dp = (f[k] - kc * p[k]) / dc, ddp = (df - kc * dp) / dc;
    const double mass = m.k_M * task_mass[k], damping = 2 * m.damping_ratio * std::sqrt(m.stiffness_N_m * mass);
    out[k] = p[k] + (mass * ddp + damping * dp + f[k]) / m.stiffness_N_m;
  }
  return out;
}

}  // namespace

GraspForceModel grasp_force_model(const scenario::Scenario& s, const scenario::AdmittanceSettings& a) {
  GraspForceModel m;
  m.internal_force_N = s.contact.grasp_force_N;
  m.normal_force_min_N = s.contact.normal_force_min_N;
  m.normal_force_max_N = s.contact.normal_force_max_N;
  m.friction_coefficient = s.contact.friction_coefficient;
  m.stiffness_N_m = a.K_E[0];
  m.damping_ratio = a.xi[0];
  m.k_M = a.k_M[0];
  m.contact_stiffness_N_m = s.sil.contact_stiffness_N_m;
  m.contact_damping_N_s_m = s.sil.contact_damping_N_s_m;
  return m;
}

GraspForceProfile grasp_force_profile(const GraspForceModel& m, double period_s,
                                      const std::array<ContactSeries, 2>& contacts) {
  const std::size_t n = contacts[0].normal_N.size();
  for (const ContactSeries& c : contacts)
    if (n == 0 || c.normal_N.size() != n || c.tangential_N.size() != n || c.task_mass_kg.size() != n)
      throw std::invalid_argument("grasp force profile: the contacts' series must have one value per sample");
  if (!(period_s > 0 && m.friction_coefficient > 0 && m.stiffness_N_m > 0 && m.contact_stiffness_N_m > 0 &&
        m.contact_damping_N_s_m > 0))
    throw std::invalid_argument(
        "grasp force profile: period, μ, k₁ and the contact's stiffness and damping must be > 0");

  // The tube's centre, smoothed, then as much of it as keeps the worst margin largest.
  const Tube tube = internal_force_tube(m, contacts);
  std::vector<double> centre(n);
  for (std::size_t k = 0; k < n; ++k) centre[k] = 0.5 * (tube.lower[k] + tube.upper[k]);
  const std::vector<double> smooth = gaussian_smooth(centre, m.smoothing_s / period_s);
  GraspForceProfile out;
  out.blend = best_blend(tube, m.internal_force_N, smooth);
  out.internal_N = blended(m.internal_force_N, smooth, out.blend);

  // Each contact's f_N* and the penetration that makes it. The object's share of f_N has kinks where
  // the path jerk jumps; inverted exactly they would ask the set-point for millimetre spikes (the
  // admittance's mass accelerated against the pad's damping), so the inversion sees it smoothed
  // like the internal force: what is left the object's own float between the pads takes, as it does
  // under the paper's constant penetration.
  std::array<std::vector<double>, 2> plan_normal;
  for (int i = 0; i < 2; ++i) {
    const ContactSeries& c = contacts[i];
    plan_normal[i] = c.normal_N;
    std::vector<double> share(n);
    for (std::size_t k = 0; k < n; ++k) share[k] = c.normal_N[k] - m.internal_force_N;
    const std::vector<double> smooth_share = gaussian_smooth(share, m.smoothing_s / period_s);
    out.normal_N[i].resize(n);
    std::vector<double> pressed(n);
    for (std::size_t k = 0; k < n; ++k) {
      out.normal_N[i][k] = out.internal_N[k] + share[k];
      pressed[k] = out.internal_N[k] + smooth_share[k];
    }
    out.penetration_m[i] = penetration_for(m, period_s, pressed, c.task_mass_kg);
  }
  out.margins = margins_of(m, out.normal_N, contacts);
  out.constant_margins = margins_of(m, plan_normal, contacts);
  return out;
}

}  // namespace cograsp::task
