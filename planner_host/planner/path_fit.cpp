#include "planner_host/planner/path_fit.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {
namespace {

std::vector<double> chord_lengths(const std::vector<scenario::Vec6>& w) {
  std::vector<double> u{0.0};
  for (std::size_t k = 1; k < w.size(); ++k) {
    double d = 0;
    for (int j = 0; j < 6; ++j) d += (w[k][j] - w[k - 1][j]) * (w[k][j] - w[k - 1][j]);
    u.push_back(u.back() + std::sqrt(d));
  }
  for (double& x : u) x /= u.back();
  return u;
}

}  // namespace

scenario::Vec6 JointSpline::at(double s) const {
  const auto a = first->expand<0>(s), b = second->expand<0>(s);
  return {a[0].c[0], a[1].c[0], a[2].c[0], b[0].c[0], b[1].c[0], b[2].c[0]};
}

JointSpline spline_through(const std::vector<scenario::Vec6>& w) {
  JointSpline sp;
  sp.knots = chord_lengths(w);
  std::vector<num::Vec3<double>> a, b;
  for (const auto& q : w) a.push_back({q[0], q[1], q[2]}), b.push_back({q[3], q[4], q[5]});
  sp.first = std::make_unique<path::QuinticSpline>(sp.knots, a);
  sp.second = std::make_unique<path::QuinticSpline>(sp.knots, b);
  return sp;
}

PathFit fit_path(const std::vector<scenario::Vec6>& w, double tolerance_rad) {
  const std::vector<double> u = chord_lengths(w);
  const std::size_t n = w.size();
  PathFit fit;
  for (std::size_t k = 0; k < 9; ++k) fit.kept.push_back(k * (n - 1) / 8);  // a first guess
  fit.kept.erase(std::unique(fit.kept.begin(), fit.kept.end()), fit.kept.end());
  for (;;) {
    std::vector<scenario::Vec6> knots_q;
    for (std::size_t i : fit.kept) knots_q.push_back(w[i]);
    const JointSpline sp = spline_through(knots_q);
    // Each interval's worst waypoint, at its chord position mapped between the interval's knots.
    std::vector<std::size_t> next{fit.kept.front()};
    fit.deviation_rad = 0;
    bool refined = false;
    for (std::size_t k = 0; k + 1 < fit.kept.size(); ++k) {
      const std::size_t a = fit.kept[k], b = fit.kept[k + 1];
      double worst = 0;
      for (std::size_t i = a + 1; i < b; ++i) {
        const double s = sp.knots[k] + (u[i] - u[a]) / (u[b] - u[a]) * (sp.knots[k + 1] - sp.knots[k]);
        const scenario::Vec6 q = sp.at(s);
        for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(q[j] - w[i][j]));
      }
      fit.deviation_rad = std::max(fit.deviation_rad, worst);
      if (worst > tolerance_rad && b - a > 1) next.push_back((a + b) / 2), refined = true;
      next.push_back(b);
    }
    if (!refined) return fit;
    fit.kept = next;
  }
}

}  // namespace cograsp::planner
