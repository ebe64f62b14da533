#include "planner_host/planner/path_fit.hpp"

#include <algorithm>
#include <cmath>

namespace cograsp::planner {
namespace {

std::vector<double> chord_lengths(const std::vector<scenario::JointValues>& w) {
  std::vector<double> u{0.0};
  for (std::size_t k = 1; k < w.size(); ++k) {
    double d = 0;
    for (std::size_t j = 0; j < w[k].size(); ++j) d += (w[k][j] - w[k - 1][j]) * (w[k][j] - w[k - 1][j]);
    u.push_back(u.back() + std::sqrt(d));
  }
  for (double& x : u) x /= u.back();
  return u;
}

}  // namespace

scenario::JointValues JointSpline::at(double s) const {
  scenario::JointValues q(joints);
  for (int g = 0; 3 * g < joints; ++g) {
    const auto e = groups[g]->expand<0>(s);
    for (int j = 3 * g; j < std::min(joints, 3 * g + 3); ++j) q[j] = e[j % 3].c[0];
  }
  return q;
}

JointMotion JointSpline::motion(double s) const {
  JointMotion m;
  m.joints = joints;
  for (int g = 0; 3 * g < joints; ++g) {
    const auto e = groups[g]->expand<3>(s);
    for (int j = 3 * g; j < std::min(joints, 3 * g + 3); ++j) {
      const auto& x = e[j % 3];
      m.q[j] = x.derivative(0), m.dq[j] = x.derivative(1), m.ddq[j] = x.derivative(2), m.dddq[j] = x.derivative(3);
    }
  }
  return m;
}

JointSpline spline_through(const std::vector<scenario::JointValues>& w) {
  JointSpline sp;
  sp.joints = static_cast<int>(w.front().size());
  sp.knots = chord_lengths(w);
  for (int g = 0; 3 * g < sp.joints; ++g) {
    std::vector<num::Vec3<double>> values;
    const auto at = [&](const scenario::JointValues& q, int j) { return j < sp.joints ? q[j] : 0.0; };
    for (const auto& q : w) values.push_back({at(q, 3 * g), at(q, 3 * g + 1), at(q, 3 * g + 2)});
    sp.groups.push_back(std::make_unique<path::QuinticSpline>(sp.knots, values));
  }
  return sp;
}

PathFit fit_path(const std::vector<scenario::JointValues>& w, double tolerance_rad) {
  const std::vector<double> u = chord_lengths(w);
  const std::size_t n = w.size();
  PathFit fit;
  for (std::size_t k = 0; k < 9; ++k) fit.kept.push_back(k * (n - 1) / 8);  // a first guess
  fit.kept.erase(std::unique(fit.kept.begin(), fit.kept.end()), fit.kept.end());
  for (;;) {
    std::vector<scenario::JointValues> knots_q;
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
        const scenario::JointValues q = sp.at(s);
        for (std::size_t j = 0; j < q.size(); ++j) worst = std::max(worst, std::abs(q[j] - w[i][j]));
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
