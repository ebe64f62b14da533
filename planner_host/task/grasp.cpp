#include "planner_host/task/grasp.hpp"

namespace cograsp::task {

Eigen::Matrix3d skew(const Vec3e& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

Eigen::Matrix<double, 6, 12> grasp_matrix(const Vec3e& r1, const Vec3e& r2) {
  Eigen::Matrix<double, 6, 12> W = Eigen::Matrix<double, 6, 12>::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  W.block<3, 3>(0, 0) = I;
  W.block<3, 3>(0, 6) = I;
  W.block<3, 3>(3, 0) = skew(r1);
  W.block<3, 3>(3, 3) = I;
  W.block<3, 3>(3, 6) = skew(r2);
  W.block<3, 3>(3, 9) = I;
  return W;
}

Eigen::Matrix<double, 12, 6> grasp_pseudoinverse(const Vec3e& r1, const Vec3e& r2) {
  Eigen::Matrix<double, 12, 6> P = Eigen::Matrix<double, 12, 6>::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  P.block<3, 3>(0, 0) = 0.5 * I;
  P.block<3, 3>(3, 0) = -0.5 * skew(r1);
  P.block<3, 3>(3, 3) = 0.5 * I;
  P.block<3, 3>(6, 0) = 0.5 * I;
  P.block<3, 3>(9, 0) = -0.5 * skew(r2);
  P.block<3, 3>(9, 3) = 0.5 * I;
  return P;
}

Eigen::Matrix<double, 12, 12> grasp_weighting() {
  Eigen::Matrix<double, 12, 12> G = Eigen::Matrix<double, 12, 12>::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  G.block<3, 3>(0, 3) = I;
  G.block<3, 3>(3, 0) = I;
  G.block<3, 3>(6, 9) = I;
  G.block<3, 3>(9, 6) = I;
  return G;
}

Eigen::Matrix<double, 12, 6> grasp_null_space(const Vec3e& r1, const Vec3e& r2) {
  Eigen::Matrix<double, 12, 6> V = Eigen::Matrix<double, 12, 6>::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  V.block<3, 3>(0, 0) = -I;
  V.block<3, 3>(3, 0) = skew(r1);
  V.block<3, 3>(3, 3) = -I;
  V.block<3, 3>(6, 0) = I;
  V.block<3, 3>(9, 0) = -skew(r2);
  V.block<3, 3>(9, 3) = I;
  return V;
}

Eigen::Matrix<double, 6, 12> grasp_null_space_pseudoinverse(const Vec3e& r1, const Vec3e& r2) {
  Eigen::Matrix<double, 6, 12> P = Eigen::Matrix<double, 6, 12>::Zero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  P.block<3, 3>(0, 0) = -0.5 * I;
  P.block<3, 3>(0, 6) = 0.5 * I;
  P.block<3, 3>(3, 0) = -0.5 * skew(r1);
  P.block<3, 3>(3, 3) = -0.5 * I;
  P.block<3, 3>(3, 6) = 0.5 * skew(r2);
  P.block<3, 3>(3, 9) = 0.5 * I;
  return P;
}

ObjectWrenchCoefficients object_wrench(const path::ObjectKinematics& k, double m, const Eigen::Matrix3d& inertia_body,
                                       const Vec3e& gravity) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = k.R.m[i][j];
  const Eigen::Matrix3d Theta = R * inertia_body * R.transpose();  // Θ_S in world axes
  const Vec3e dr(k.dr.x, k.dr.y, k.dr.z), ddr(k.ddr.x, k.ddr.y, k.ddr.z);
  const Vec3e w(k.omega.x, k.omega.y, k.omega.z), dw(k.domega.x, k.domega.y, k.domega.z);
  ObjectWrenchCoefficients c;
  c.a_half << 0.5 * m * dr, 0.5 * Theta * w;
  c.b << m * ddr, Theta * dw + w.cross(Theta * w);
  c.c << -m * gravity, Vec3e::Zero();  // m (r̈ - g_vec): the hands carry the weight
  return c;
}

std::array<Vec6, 2> distribute(const Vec6& h_S, const Vec3e& r1, const Vec3e& r2) {
  const Vec3e f = h_S.head<3>(), m = h_S.tail<3>();
  Vec6 h1, h2;
  h1 << 0.5 * f, 0.5 * (m - r1.cross(f));
  h2 << 0.5 * f, 0.5 * (m - r2.cross(f));
  return {h1, h2};
}

std::array<Vec6, 2> internal_wrenches(const Vec3e& f_I, const Vec3e& m_I, const Vec3e& r1, const Vec3e& r2) {
  Vec6 h1, h2;
  h1 << -f_I, -m_I + r1.cross(f_I);
  h2 << f_I, m_I - r2.cross(f_I);
  return {h1, h2};
}

}  // namespace cograsp::task
