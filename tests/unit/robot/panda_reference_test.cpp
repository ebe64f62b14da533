// The Panda of examples/robots/panda.urdf held against its sources, recomputed here without the URDF
// or the model code: the Franka documentation's modified DH table (4 x 4 transforms) and the
// parameters of Gaz et al. (RA-L 2019). Gravity torques are the gradient of the potential energy by
// central differences; the mass matrix is Σ m Jvᵀ Jv + Jωᵀ R I Rᵀ Jω over the links.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>

#include "planner_host/robot/load_urdf.hpp"
#include "planner_host/robot/model_report.hpp"

namespace cograsp::robot {
namespace {

constexpr int kN = 7;
// Modified DH: a_{i-1}, d_i, α_{i-1} (Franka documentation), the flange at d = 0.107 beyond joint 7.
constexpr double kA[kN] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
constexpr double kD[kN] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
constexpr double kAlpha[kN] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
constexpr double kFlange = 0.107;
// Gaz et al., supplementary material tables VIII and IX: mass, centre of mass and inertia about it
// (xx, xy, xz, yy, yz, zz) in the DH frame of each link.
constexpr double kMass[kN] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522};
constexpr double kCom[kN][3] = {{3.875e-03, 2.081e-03, 0},
                                {-3.141e-03, -2.872e-02, 3.495e-03},
                                {2.7518e-02, 3.9252e-02, -6.6502e-02},
                                {-5.317e-02, 1.04419e-01, 2.7454e-02},
                                {-1.1953e-02, 4.1065e-02, -3.8437e-02},
                                {6.0149e-02, -1.4117e-02, -1.0517e-02},
                                {1.0517e-02, -4.252e-03, 6.1597e-02}};
constexpr double kInertia[kN][6] = {{7.0337e-01, -1.3900e-04, 6.7720e-03, 7.0661e-01, 1.9169e-02, 9.1170e-03},
                                    {7.9620e-03, -3.9250e-03, 1.0254e-02, 2.8110e-02, 7.0400e-04, 2.5995e-02},
                                    {3.7242e-02, -4.7610e-03, -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02},
                                    {2.5853e-02, 7.7960e-03, -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02},
                                    {3.5549e-02, -2.1170e-03, -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03},
                                    {1.9640e-03, 1.0900e-04, -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03},
                                    {1.2516e-02, -4.2800e-04, -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03}};
constexpr double kG = 9.81;
using Q7 = Eigen::Matrix<double, kN, 1>;

// The DH frames 1..7 in the base frame at q: Rx(α) Tx(a) Rz(q) Tz(d) each.
std::array<Eigen::Isometry3d, kN> dh_frames(const Q7& q) {
  std::array<Eigen::Isometry3d, kN> T;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kN; ++i) {
    t = t * Eigen::AngleAxisd(kAlpha[i], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(kA[i], 0, 0) *
        Eigen::AngleAxisd(q(i), Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, kD[i]);
    T[i] = t;
  }
  return T;
}

Eigen::Vector3d com_in_base(const std::array<Eigen::Isometry3d, kN>& T, int i) {
  return T[i] * Eigen::Vector3d(kCom[i][0], kCom[i][1], kCom[i][2]);
}

double potential(const Q7& q) {
  const auto T = dh_frames(q);
  double U = 0;
  for (int i = 0; i < kN; ++i) U += kMass[i] * kG * com_in_base(T, i).z();
  return U;
}

Q7 gravity_torque(const Q7& q) {  // ∂U/∂q: the torques that hold the arm still
  Q7 g;
  const double h = 1e-6;
  for (int k = 0; k < kN; ++k) {
    Q7 a = q, b = q;
    a(k) -= h, b(k) += h;
    g(k) = (potential(b) - potential(a)) / (2 * h);
  }
  return g;
}

Eigen::Matrix<double, kN, kN> mass_matrix(const Q7& q) {
  const auto T = dh_frames(q);
  Eigen::Matrix<double, kN, kN> M = Eigen::Matrix<double, kN, kN>::Zero();
  const double h = 1e-6;
  for (int i = 0; i < kN; ++i) {
    Eigen::Matrix<double, 3, kN> Jv = Eigen::Matrix<double, 3, kN>::Zero(), Jw = Jv;
    for (int k = 0; k <= i; ++k) {
      Q7 a = q, b = q;
      a(k) -= h, b(k) += h;
      Jv.col(k) = (com_in_base(dh_frames(b), i) - com_in_base(dh_frames(a), i)) / (2 * h);
      Jw.col(k) = T[k].linear().col(2);  // joint k turns about z of its DH frame
    }
    const double* I = kInertia[i];
    Eigen::Matrix3d Ic;
    Ic << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
    const Eigen::Matrix3d R = T[i].linear();
    M += kMass[i] * Jv.transpose() * Jv + Jw.transpose() * R * Ic * R.transpose() * Jw;
  }
  return M;
}

Q7 random_configuration(std::mt19937& rng) {
  const RobotDescription r = load_urdf(COGRASP_SOURCE_DIR "/examples/robots/panda.urdf", "panda_link0", "panda_link8");
  Q7 q;
  for (int j = 0; j < kN; ++j)
    q(j) = std::uniform_real_distribution<double>(r.joints[j].limits.lower_rad, r.joints[j].limits.upper_rad)(rng);
  return q;
}

ModelState model_at(const Q7& q) {
  const RobotDescription r = load_urdf(COGRASP_SOURCE_DIR "/examples/robots/panda.urdf", "panda_link0", "panda_link8");
  ModelQuery query;
  query.q.assign(q.data(), q.data() + kN);
  return evaluate_model(r, query);
}

TEST(PandaReference, TheUrdfHasTheDocumentedLimits) {
  const RobotDescription r = load_urdf(COGRASP_SOURCE_DIR "/examples/robots/panda.urdf", "panda_link0", "panda_link8");
  ASSERT_EQ(r.joints.size(), 7u);
  EXPECT_DOUBLE_EQ(r.joints[3].limits.upper_rad, -0.0698);  // joint 4 never straightens
  EXPECT_DOUBLE_EQ(r.joints[5].limits.lower_rad, -0.0175);
  EXPECT_DOUBLE_EQ(r.joints[0].limits.velocity_rad_s, 2.175);
  EXPECT_DOUBLE_EQ(r.joints[6].limits.velocity_rad_s, 2.61);
  EXPECT_DOUBLE_EQ(r.joints[1].limits.effort_N_m, 87);
  EXPECT_DOUBLE_EQ(r.joints[4].limits.effort_N_m, 12);
}

TEST(PandaReference, FlangeAtZeroIsTheDocumentedPose) {
  // At q = 0 the flange is 0.088 m forward and 0.333 + 0.316 + 0.384 - 0.107 m up, z pointing down.
  const ModelState m = model_at(Q7::Zero());
  EXPECT_NEAR(m.fk[3], 0.088, 1e-12);
  EXPECT_NEAR(m.fk[7], 0.0, 1e-12);
  EXPECT_NEAR(m.fk[11], 0.926, 1e-12);
  EXPECT_NEAR(m.fk[10], -1.0, 1e-12);  // R_zz
}

TEST(PandaReference, ForwardKinematicsGravityAndMassMatrixMatchTheDhRecomputation) {
  std::mt19937 rng(2019);
  for (int trial = 0; trial < 20; ++trial) {
    const Q7 q = random_configuration(rng);
    const ModelState m = model_at(q);
    const Eigen::Isometry3d flange = dh_frames(q)[kN - 1] * Eigen::Translation3d(0, 0, kFlange);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(m.fk[4 * r + 3], flange.translation()(r), 1e-12) << "trial " << trial;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.fk[4 * r + c], flange.linear()(r, c), 1e-12) << "trial " << trial;
    }
    const Q7 g = gravity_torque(q);
    const Eigen::Matrix<double, kN, kN> M = mass_matrix(q);
    for (int j = 0; j < kN; ++j) {
      EXPECT_NEAR(m.gravity[j], g(j), 1e-6) << "trial " << trial << ", joint " << j + 1;
      for (int k = 0; k < kN; ++k) EXPECT_NEAR(m.mass_matrix[kN * j + k], M(j, k), 1e-7) << trial << ": M" << j << k;
    }
  }
}

// The comparison is not blind: 10 g more on link 3 of the URDF's model is seen in both.
TEST(PandaReference, TheComparisonSeesTenGramsOnOneLink) {
  std::mt19937 rng(7);
  const Q7 q = random_configuration(rng);
  RobotDescription r = load_urdf(COGRASP_SOURCE_DIR "/examples/robots/panda.urdf", "panda_link0", "panda_link8");
  r.joints[2].body.mass += 0.01;
  ModelQuery query;
  query.q.assign(q.data(), q.data() + kN);
  const ModelState m = evaluate_model(r, query);
  const Q7 g = gravity_torque(q);
  const Eigen::Matrix<double, kN, kN> M = mass_matrix(q);
  double gravity_error = 0, mass_error = 0;
  for (int j = 0; j < kN; ++j) {
    gravity_error = std::max(gravity_error, std::abs(m.gravity[j] - g(j)));
    for (int k = 0; k < kN; ++k) mass_error = std::max(mass_error, std::abs(m.mass_matrix[kN * j + k] - M(j, k)));
  }
  EXPECT_GT(gravity_error, 1e-3);  // far beyond the 1e-6 the match above holds
  EXPECT_GT(mass_error, 1e-5);     // and the 1e-7
}

}  // namespace
}  // namespace cograsp::robot
