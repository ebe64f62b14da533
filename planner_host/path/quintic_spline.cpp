#include "planner_host/path/quintic_spline.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>

namespace cograsp::path {
namespace {

// d^r/dt^r of t^j at t, i.e. j!/(j-r)! t^(j-r).
double power_derivative(int j, int r, double t) {
  if (r > j) return 0.0;
  double f = 1;
  for (int i = 0; i < r; ++i) f *= (j - i);
  return f * std::pow(t, j - r);
}

}  // namespace

QuinticSpline::QuinticSpline(std::vector<double> knots, const std::vector<num::Vec3<double>>& values)
    : knots_(std::move(knots)) {
  const int m = static_cast<int>(knots_.size()) - 1;  // segments
  if (m < 1 || values.size() != knots_.size())
    throw std::invalid_argument("QuinticSpline: need >= 2 knots and a value per knot");
  for (int k = 0; k < m; ++k)
    if (!(knots_[k + 1] > knots_[k])) throw std::invalid_argument("QuinticSpline: knots must increase");
  const int n = 6 * m;
  // The system is banded (each row touches one or two segments): sparse LU solves it in O(m); a
  // dense one took minutes for a thousand waypoints.
  std::vector<Eigen::Triplet<double>> A;
  A.reserve(static_cast<std::size_t>(12 * n));
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
  int row = 0;
  auto h = [&](int k) { return knots_[k + 1] - knots_[k]; };
  // Interpolation at both ends of every segment.
  for (int k = 0; k < m; ++k) {
    for (int end = 0; end < 2; ++end, ++row) {
      for (int j = 0; j < 6; ++j) A.emplace_back(row, 6 * k + j, power_derivative(j, 0, end));
      for (int d = 0; d < 3; ++d) b(row, d) = values[k + end][d];
    }
  }
  // C^4 at interior knots, derivatives with respect to s (1/h^r per derivative).
  for (int k = 0; k + 1 < m; ++k)
    for (int r = 1; r <= 4; ++r, ++row) {
      for (int j = 0; j < 6; ++j) {
        A.emplace_back(row, 6 * k + j, power_derivative(j, r, 1.0) / std::pow(h(k), r));
        A.emplace_back(row, 6 * (k + 1) + j, -power_derivative(j, r, 0.0) / std::pow(h(k + 1), r));
      }
    }
  // Ends: second and third derivatives zero.
  for (int r = 2; r <= 3; ++r) {
    for (int j = 0; j < 6; ++j) A.emplace_back(row, j, power_derivative(j, r, 0.0));
    ++row;
    for (int j = 0; j < 6; ++j) A.emplace_back(row, 6 * (m - 1) + j, power_derivative(j, r, 1.0));
    ++row;
  }
  Eigen::SparseMatrix<double> S(n, n);
  S.setFromTriplets(A.begin(), A.end());  // zero entries are kept, so the pattern is the same for any knots
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(S);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("QuinticSpline: the knots give no unique spline");
  const Eigen::MatrixXd x = lu.solve(b);
  if (lu.info() != Eigen::Success || !x.allFinite())
    throw std::invalid_argument("QuinticSpline: the knots give no unique spline");
  coefficients_.resize(m);
  for (int k = 0; k < m; ++k)
    for (int d = 0; d < 3; ++d)
      for (int j = 0; j < 6; ++j) coefficients_[k][d][j] = x(6 * k + j, d);
}

int QuinticSpline::segment_of(double s) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  const int k = static_cast<int>(it - knots_.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(knots_.size()) - 2);
}

}  // namespace cograsp::path
